package org.posegen.skeleton.fit;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Locale;

import org.junit.jupiter.api.Test;

/**
 * Hands drawn over the body at the end of an arm that makes a loop with it (hands on the hips over
 * the shirt, hands on the thighs over the trousers): the alpha shows where the arm rejoins the body,
 * not the hand, so the fit finds the hand from the drawing's colours and lines ({@link HandOnBody}).
 * Regression for the hostile tester's hands-on-hips drawing, whose fitted hand bones ran 21.6 px
 * past the drawn hands over the shirt, so the parts gave the hands to the torso.
 */
class HandsOverTheBodyTest {
    /** The wrist lies this close to the drawn wrist, in px (the figures are 660 to 700 px tall: under 1 % of the height). */
    static final double WRIST_PX = 6;

    /**
     * On the three drawn figures (round hands on sleeves with outlines; mittens on bare forearms
     * without outlines; hands with fingers on the thighs) the fit is within the usual targets
     * (mean <= 2.5 %, largest <= 8 % of the height), each hand's tip lies inside the drawn hand and
     * its wrist within {@link #WRIST_PX} of the drawn wrist.
     */
    @Test
    void theWristAndTipOfAHandOverTheBodyAreInTheDrawnHand() {
        for (SyntheticFigure f : FitCases.handsOverTheBody()) {
            BufferedImage p = f.draw();
            FitCases.Case c = new FitCases.Case(f.name, "drawn by program", p, f.joints.clone());
            double[] j = Biped.joints(BipedFit.fit(p).rig());
            FitCases.Error e = FitCases.error(j, c);
            assertTrue(e.mean() <= 2.5 && e.max() <= 8, String.format(Locale.ROOT, "%s: mean %.2f%%, largest %.2f%% (%s)", f.name,
                    e.mean(), e.max(), e.worst()));
            for (int side = 0; side < 2; side++) {
                int wrist = 6 + 4 * side, tip = 7 + 4 * side;
                double off = Math.hypot(j[2 * wrist] - f.joints[2 * wrist], j[2 * wrist + 1] - f.joints[2 * wrist + 1]);
                assertTrue(off <= WRIST_PX, f.name + ": " + Biped.JOINTS.get(wrist) + " is " + off + " px from the drawn wrist");
                assertTrue(f.hands[side].contains(j[2 * tip], j[2 * tip + 1]), String.format(Locale.ROOT,
                        "%s: %s at (%.1f, %.1f) is not in the drawn hand", f.name, Biped.JOINTS.get(tip), j[2 * tip], j[2 * tip + 1]));
            }
        }
    }

    /**
     * The same figures in one flat colour show no hand over the body (no lines, no colours): the
     * wrist stays where the arm rejoins the body, farther from the drawn wrist, and the fit says it
     * is unsure of the tip; so the drawing, not the outline, found the hands.
     */
    @Test
    void inOneFlatColourTheHandIsNotFound() {
        for (SyntheticFigure f : FitCases.handsOverTheBody()) {
            FitResult r = BipedFit.fit(BipedFitTest.flat(f.draw()));
            double[] j = Biped.joints(r.rig());
            for (int side = 0; side < 2; side++) {
                int wrist = 6 + 4 * side, tip = 7 + 4 * side;
                double off = Math.hypot(j[2 * wrist] - f.joints[2 * wrist], j[2 * wrist + 1] - f.joints[2 * wrist + 1]);
                assertTrue(off > WRIST_PX, f.name + " in one colour: " + Biped.JOINTS.get(wrist) + " is only " + off + " px off");
                assertTrue(r.confidence(tip) < FitResult.UNSURE, f.name + " in one colour: " + Biped.JOINTS.get(tip) + " is sure");
            }
        }
    }
}
