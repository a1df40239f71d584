package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.SharedRenderer;

/**
 * A sleeve of the shirt's colour beside a badge, with a rig as far off as the automatic fit's can
 * be: shoulders flat and up to 20 px low, the spine ending at them ({@link FlatShoulderFigure}, a
 * figure drawn after {@link JointCut}'s body side was written and not tuned on). The arm's parts
 * carry little of the chest, and raising the arm neither drags nor tears the body. Measured with
 * the JointCut before its body side, the torso pixels in the right arm's parts were 0.5-0.8 % of the
 * arm's area with the seam drawn all the way up and 8.4-8.5 % with it drawn half way (the cut ran
 * from the seam's top through the badge to the collar, and half the badge rose with the arm); now
 * 0.1 % and 1.7-6.2 %. With no seam drawn at all (not asserted) they are 5.7-19.2 % (were 19.3-40.9 %).
 */
class FlatShoulderTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    static RiggedCharacter character(FlatShoulderFigure f) {
        return RiggedCharacter.bind(f.picture, f.rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    @ParameterizedTest
    @CsvSource({"1, 0", "1, 10", "1, 20", "0.5, 0", "0.5, 10", "0.5, 20"})
    void theArmsPartsCarryLittleOfTheChest(double seam, double drop) {
        FlatShoulderFigure f = FlatShoulderFigure.draw(seam, drop);
        PartMap map = Parts.map(character(f));
        PartGroups g = map.groups();
        int upper = g.partOf(f.rig.indexOf("upper_arm_r")), fore = g.partOf(f.rig.indexOf("lower_arm_r"));
        int area = 0, carried = 0;
        for (int i = 0; i < f.armR.length; i++) {
            area += f.armR[i] ? 1 : 0;
            int l = map.labels()[i];
            carried += f.torso[i] && (l == upper || l == fore) ? 1 : 0;
        }
        assertTrue(carried <= 0.07 * area, "seam " + seam + ", shoulders " + drop + " px low: " + carried
                + " torso pixels in the right arm's parts (arm " + area + " px)");
    }

    @ParameterizedTest
    @CsvSource({"1, 0", "1, 20", "0.5, 10", "0.5, 20"})
    void raisingTheArmNeitherDragsNorTearsTheBody(double seam, double drop) {
        FlatShoulderFigure f = FlatShoulderFigure.draw(seam, drop);
        String what = "seam " + seam + ", shoulders " + drop + " px low, arm to ";
        for (double angle : new double[]{330, 30}) {
            RiggedCharacter c = character(f);
            ArmRaise.Raise parts = ArmRaise.raise(GL.get(), c, PartedCharacter.of(c, Parts.map(c)), f.armR, angle);
            assertTrue(parts.stray() <= 0.05, what + angle + ": stray with parts " + parts.stray());
            assertTrue(parts.torn() <= 0.05, what + angle + ": torn with parts " + parts.torn());
            double none = ArmRaise.raise(GL.get(), character(f), null, f.armR, angle).stray();
            assertTrue(none > 0.10, what + angle + ": without parts the body is dragged along (" + none + "), or the case shows nothing");
        }
    }
}
