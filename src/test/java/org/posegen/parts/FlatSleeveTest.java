package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;

import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.SharedRenderer;

/**
 * Flat drawings with no outline whose sleeves have the shirt's colour and touch it
 * ({@link FlatSleeveFigure}: shirt width, neck width and shoulder slope varied; one with an arm
 * across the chest). Nothing but the silhouette tells a sleeve from the chest, so the arm's parts
 * must stop about where the arm's width (as the silhouette shows it beside the bone) ends. Asserted
 * is what a user sees: the share of the torso's pixels that the arms' parts take, how much of the
 * right arm its parts keep, what raising the arm drags or tears, and the colour the raised arm
 * uncovers (the shirt's, not the neck's skin). Before {@link LimbReach}'s seamless rule the arms'
 * parts took 3.8-15.5 % of the torso on the hanging figures (a V of the chest up to the neck), and
 * on the figure with the arm across the torso kept 802 of its 5,000 pixels (stray 90.9 %, torn
 * 7.8 % with the right arm raised to 330 degrees); now 1.1-2.9 % and 5.1 %, the right forearm keeps
 * 91-92 % of its pixels, stray is at most 1.6 % and torn at most 1.3 %.
 */
class FlatSleeveTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    /** Five figures with hanging arms (shirt width, neck width, shoulder slope varied) and one with an arm across the chest. */
    static List<FlatSleeveFigure> figures() {
        return List.of(FlatSleeveFigure.draw(28, 6, 6, false), FlatSleeveFigure.draw(40, 6, 6, false),
                FlatSleeveFigure.draw(28, 10, 0, false), FlatSleeveFigure.draw(36, 8, 14, false),
                FlatSleeveFigure.draw(48, 12, 10, false), FlatSleeveFigure.draw(28, 6, 6, true));
    }

    static RiggedCharacter character(FlatSleeveFigure f) {
        return RiggedCharacter.bind(f.picture, f.rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    /**
     * {torso pixels in any arm's parts / torso area, right arm pixels in its parts / its area, right
     * forearm and hand pixels in their part / their area}.
     */
    static double[] shares(FlatSleeveFigure f, PartMap map) {
        PartGroups g = map.groups();
        int[] armParts = {part(f, g, "upper_arm_l"), part(f, g, "lower_arm_l"), part(f, g, "upper_arm_r"), part(f, g, "lower_arm_r")};
        int torso = 0, carried = 0, arm = 0, kept = 0;
        for (int i = 0; i < f.torso.length; i++) {
            int l = map.labels()[i];
            boolean inArm = l == armParts[0] || l == armParts[1] || l == armParts[2] || l == armParts[3];
            torso += f.torso[i] ? 1 : 0;
            carried += f.torso[i] && inArm ? 1 : 0;
            arm += f.armR[i] ? 1 : 0;
            kept += f.armR[i] && (l == armParts[2] || l == armParts[3]) ? 1 : 0;
        }
        int fore = 0, foreKept = 0, forePart = part(f, g, "lower_arm_r");
        for (int i = 0; i < f.forearmR.length; i++) {
            fore += f.forearmR[i] ? 1 : 0;
            foreKept += f.forearmR[i] && map.labels()[i] == forePart ? 1 : 0;
        }
        return new double[]{(double) carried / torso, (double) kept / arm, (double) foreKept / fore};
    }

    static int part(FlatSleeveFigure f, PartGroups g, String bone) {
        return g.partOf(f.rig.indexOf(bone));
    }

    @ParameterizedTest
    @MethodSource("figures")
    void theArmsPartsStopWhereTheArmEnds(FlatSleeveFigure f) {
        double[] s = shares(f, Parts.map(character(f)));
        // a forearm of the shirt's colour across the chest cannot be seen: some error is fair there
        assertTrue(s[0] <= (f.across ? 0.07 : 0.04), f + ": " + s[0] + " of the torso's pixels in the arms' parts");
        assertTrue(s[1] >= (f.across ? 0.70 : 0.85), f + ": the right arm's parts keep only " + s[1] + " of it");
        assertTrue(s[2] >= 0.85, f + ": the right forearm's part keeps only " + s[2] + " of it");
    }

    @ParameterizedTest
    @MethodSource("figures")
    void raisingTheArmNeitherTearsTheChestNorShowsSkinThere(FlatSleeveFigure f) {
        for (double angle : new double[]{330, 30}) {
            RiggedCharacter c = character(f);
            PartedCharacter pc = PartedCharacter.of(c, Parts.map(c));
            ArmRaise.Raise r = ArmRaise.raise(GL.get(), c, pc, f.armR, angle);
            BufferedImage posed = ArmRaise.render(GL.get(), c, pc);
            double[] uncovered = uncovered(f, c, posed, angle);
            assertTrue(r.stray() <= 0.05, f + ", arm to " + angle + ": stray " + r.stray());
            assertTrue(r.torn() <= 0.05, f + ", arm to " + angle + ": torn " + r.torn());
            assertTrue(uncovered[0] <= 0.05, f + ", arm to " + angle + ": " + uncovered[0] + " of the uncovered shirt is skin-coloured");
            assertTrue(uncovered[1] <= 30, f + ", arm to " + angle + ": the uncovered shirt differs by " + uncovered[1]);
        }
    }

    /**
     * Of the shirt (what shows of it and what the right arm covers) off the raised arm and farther
     * than the arm's width from its shoulder (where the two blend): {share transparent or nearer the
     * skin's colour than the shirt's, mean largest-channel difference from the shirt's colour} in the
     * posed render.
     */
    static double[] uncovered(FlatSleeveFigure f, RiggedCharacter c, BufferedImage posed, double angle) {
        BoneData upper = c.rig().bone(c.rig().indexOf("upper_arm_r"));
        double restAngle = Math.toDegrees(Math.atan2(-(upper.endY() - upper.startY()), upper.endX() - upper.startX()));
        int w = f.width, h = f.height;
        boolean[] away = ArmRaise.dilate(ArmRaise.turned(f.armR, w, h, upper.startX(), upper.startY(), 270 + angle - restAngle), w, h, 3);
        int n = 0, skin = 0;
        double diff = 0;
        for (int i = 0; i < w * h; i++) {
            int x = i % w, y = i / w;
            if (!(f.underArmR[i] || f.torso[i]) || away[i] || Math.hypot(x + 0.5 - upper.startX(), y + 0.5 - upper.startY()) < 17) {
                continue;
            }
            int p = posed.getRGB(x, y);
            n++;
            int toShirt = ArmRaise.maxChannelDiff(p, f.shirt), toSkin = ArmRaise.maxChannelDiff(p, f.skin);
            skin += (p >>> 24) < 128 || toSkin < toShirt ? 1 : 0;
            diff += toShirt;
        }
        return new double[]{n == 0 ? 0 : (double) skin / n, n == 0 ? 0 : diff / n};
    }
}
