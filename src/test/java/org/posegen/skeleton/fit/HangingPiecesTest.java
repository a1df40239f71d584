package org.posegen.skeleton.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.Rectangle;
import java.awt.geom.Ellipse2D;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;

/**
 * Pictograms whose pieces the drawing sets apart by thin white gaps (as the restroom-sign people of
 * Open Clip Art's {@code man01} and {@code woman01} are drawn): a leg under the torso, a skirt under
 * the chest, legs under the skirt. Drawn here in one colour on 420 x 700 pictures: a round head apart
 * over a body whose arms a slit parts from it, and the pieces under it parted by a gap of
 * {@link #GAP} px. Before, the fit refused them ("not a limb", "3 separate figures"); each joint is
 * now asserted inside the piece the picture draws it in.
 */
class HangingPiecesTest {
    static final int GAP = 10;
    static final Rectangle ARM_L = new Rectangle(100, 215, 48, 180), ARM_R = new Rectangle(272, 215, 48, 180);
    /** The man's legs; the woman's are these from {@link #SKIRT} down. */
    static final Rectangle LEG_L = new Rectangle(168, 415 + GAP, 38, 220), LEG_R = new Rectangle(214, 415 + GAP, 38, 220);
    /** The woman's skirt's bottom. */
    static final int SKIRT = 480;

    /** The head, and the chest with the shoulders and both arms (slits of 14 px part the arms from the chest). */
    private static BufferedImage body(int chestBottom) {
        BufferedImage p = new BufferedImage(420, 700, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = p.createGraphics();
        g.setColor(Color.BLACK);
        g.fill(new Ellipse2D.Double(160, 20, 100, 100));
        g.fillRoundRect(100, 140, 220, 90, 30, 30); // the shoulders
        g.fill(ARM_L);
        g.fill(ARM_R);
        g.fillRect(162, 140, 96, chestBottom - 140);
        g.dispose();
        return p;
    }

    /** A man: the right leg goes on from the torso, the left one hangs under a gap across its top and beside the other. */
    static BufferedImage man() {
        BufferedImage p = body(415);
        Graphics2D g = p.createGraphics();
        g.setColor(Color.BLACK);
        g.fill(LEG_L);
        g.fillRect(LEG_R.x, 415, LEG_R.width, LEG_R.height + GAP); // joined to the torso
        g.dispose();
        return p;
    }

    /**
     * A woman: the chest ends at 350, a skirt (a trapezoid widening past the arms' ends, clear of them)
     * hangs under a gap, the legs under another.
     */
    static BufferedImage woman() {
        BufferedImage p = body(350);
        Graphics2D g = p.createGraphics();
        g.setColor(Color.BLACK);
        g.fill(new Polygon(new int[]{166, 254, 290, 130}, new int[]{350 + GAP, 350 + GAP, SKIRT, SKIRT}, 4));
        g.fill(womanLeg(LEG_L));
        g.fill(womanLeg(LEG_R));
        g.dispose();
        return p;
    }

    private static Rectangle womanLeg(Rectangle leg) {
        return new Rectangle(leg.x, SKIRT + GAP, leg.width, leg.y + leg.height - SKIRT - GAP);
    }

    @Test
    void aPictogramManWithALegDrawnApartIsFittedWithEachJointInItsPiece() {
        FitResult fit = BipedFit.fit(man());
        assertTrue(String.join(" ", fit.notes()).contains("drawn apart by a thin gap"), fit.report());
        assertJointsInTheirPieces(fit, 415 - 60);
    }

    @Test
    void aPictogramWomanWithASkirtAndLegsDrawnApartIsFittedWithEachJointInItsPiece() {
        FitResult fit = BipedFit.fit(woman());
        assertTrue(String.join(" ", fit.notes()).contains("drawn apart by a thin gap"), fit.report());
        assertJointsInTheirPieces(fit, 350);
        double[] j = Biped.joints(fit.rig());
        for (String ankle : new String[]{"lower_leg_l", "lower_leg_r"}) {
            int k = Biped.JOINTS.indexOf(ankle);
            assertTrue(j[2 * k + 1] > SKIRT + GAP, ankle + " at y " + j[2 * k + 1] + " is not in the legs under the skirt");
        }
    }

    /** A flat shadow under the feet, apart by the same gap, is no piece of the figure: the feet stay above it. */
    @Test
    void aShadowUnderTheFeetIsNotJoined() {
        BufferedImage p = man();
        Graphics2D g = p.createGraphics();
        g.setColor(new Color(0, 0, 0, 255));
        g.fill(new Ellipse2D.Double(120, LEG_L.y + LEG_L.height + GAP, 180, 24));
        g.dispose();
        FitResult fit = BipedFit.fit(p);
        double[] j = Biped.joints(fit.rig());
        for (String foot : new String[]{"foot_l", "foot_r"}) {
            int k = Biped.JOINTS.indexOf(foot);
            assertTrue(j[2 * k + 1] < LEG_L.y + LEG_L.height + GAP / 2.0, foot + " tip at y " + j[2 * k + 1] + " is on the shadow");
        }
        assertEquals(joined(BipedFit.fit(man())), joined(fit), "the shadow was joined as a piece");
    }

    private static String joined(FitResult fit) {
        return fit.notes().stream().filter(n -> n.contains("drawn apart by a thin gap")).findFirst().orElse("none");
    }

    /**
     * Each knee and ankle in its own leg's column, below {@code hipsBelow} (the picture's left leg for "_l"), the hips
     * above the knees and below {@code hipsBelow}, each wrist inside its own arm.
     */
    private static void assertJointsInTheirPieces(FitResult fit, double hipsBelow) {
        double[] j = Biped.joints(fit.rig());
        String report = fit.report();
        for (String side : new String[]{"_l", "_r"}) {
            Rectangle leg = side.equals("_l") ? LEG_L : LEG_R, arm = side.equals("_l") ? ARM_L : ARM_R;
            for (String joint : new String[]{"upper_leg" + side, "lower_leg" + side}) {
                int k = Biped.JOINTS.indexOf(joint); // in its leg's column (under the woman's skirt, too)
                assertTrue(j[2 * k] > leg.x - 2 && j[2 * k] < leg.x + leg.width + 2 && j[2 * k + 1] > hipsBelow
                        && j[2 * k + 1] < leg.y + leg.height, joint + " at " + j[2 * k] + ", " + j[2 * k + 1] + " not in its leg\n" + report);
            }
            int hip = Biped.JOINTS.indexOf("hip" + side), knee = Biped.JOINTS.indexOf("upper_leg" + side);
            assertTrue(j[2 * hip + 1] < j[2 * knee + 1] && j[2 * hip + 1] > hipsBelow, "hip" + side + " at y " + j[2 * hip + 1] + "\n" + report);
            int wrist = Biped.JOINTS.indexOf("lower_arm" + side);
            assertTrue(arm.contains(j[2 * wrist], j[2 * wrist + 1]), "lower_arm" + side + " at " + j[2 * wrist] + ", "
                    + j[2 * wrist + 1] + " not in its arm\n" + report);
        }
    }
}
