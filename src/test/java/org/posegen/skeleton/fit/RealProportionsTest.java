package org.posegen.skeleton.fit;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;

/**
 * A figure of a real person's proportions (the head an eighth of the height, as in fashion or
 * wedding clip art such as Open Clip Art's {@code groom1}) whose arms hang against its sides and
 * whose legs touch: the fit must cut the arms free along the body, which it does only below a neck.
 * Before, the neck was looked for below the widest point of the top quarter of the height, which on
 * such a figure lies in the chest, so no neck was seen and the figure was refused ("not a limb").
 */
class RealProportionsTest {
    static final int H = 800;
    static final int ARM = 34, TORSO_X0 = 190, TORSO_X1 = 330, SHOULDER_Y = 150, HAND_Y = 470;

    static BufferedImage figure() {
        BufferedImage p = new BufferedImage(520, H + 20, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = p.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(new Color(60, 60, 70));
        g.fill(new Ellipse2D.Double(215, 10, 90, 110)); // the head, 110 of 800 px
        g.fillRect(242, 110, 36, 45); // the neck
        g.fillRoundRect(TORSO_X0 - ARM, SHOULDER_Y, TORSO_X1 - TORSO_X0 + 2 * ARM, 60, 40, 40); // the shoulders
        g.fillRect(TORSO_X0, SHOULDER_Y + 20, TORSO_X1 - TORSO_X0, 300); // the torso
        g.fillRect(TORSO_X0 - ARM, SHOULDER_Y + 20, ARM, HAND_Y - SHOULDER_Y - 20); // arms against the sides
        g.fillRect(TORSO_X1, SHOULDER_Y + 20, ARM, HAND_Y - SHOULDER_Y - 20);
        g.fill(new Ellipse2D.Double(TORSO_X0 - ARM - 2, HAND_Y - 20, ARM + 4, 50)); // hands
        g.fill(new Ellipse2D.Double(TORSO_X1 - 2, HAND_Y - 20, ARM + 4, 50));
        g.fillRect(TORSO_X0 + 5, 460, 64, 330); // legs touching
        g.fillRect(TORSO_X1 - 69, 460, 64, 330);
        g.dispose();
        return p;
    }

    @Test
    void aFigureWithAHeadAnEighthOfItsHeightAndArmsAgainstItsSidesIsFitted() {
        FitResult fit = BipedFit.fit(figure());
        double[] j = Biped.joints(fit.rig());
        String report = fit.report();
        for (String side : new String[]{"_l", "_r"}) {
            double x0 = side.equals("_l") ? TORSO_X0 - ARM - 4 : TORSO_X1 - 4, x1 = x0 + ARM + 8;
            int shoulder = Biped.JOINTS.indexOf("shoulder" + side), elbow = Biped.JOINTS.indexOf("upper_arm" + side);
            int wrist = Biped.JOINTS.indexOf("lower_arm" + side);
            for (int k : new int[]{elbow, wrist}) {
                assertTrue(j[2 * k] > x0 && j[2 * k] < x1, Biped.JOINTS.get(k) + " at x " + j[2 * k] + " is not in its arm\n" + report);
            }
            assertTrue(j[2 * shoulder + 1] < j[2 * elbow + 1] && j[2 * elbow + 1] < j[2 * wrist + 1]
                    && j[2 * wrist + 1] > HAND_Y - 80 && j[2 * wrist + 1] < HAND_Y + 30, "arm" + side + " runs down to the hand\n" + report);
        }
    }
}
