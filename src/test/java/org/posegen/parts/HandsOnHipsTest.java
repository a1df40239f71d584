package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.GlTestSupport;

/**
 * A hand on the hip whose bone runs past the drawn hand onto the trousers (as a fitted rig's does)
 * does not carry the trousers away ({@link HandsOnHipsFigure}, a figure drawn for this check and not
 * tuned on). Measured before {@link LimbTips} and {@link ForeignPieces}, with the hand bone 8, 16 and
 * 24 px too long: 326, 497 and 618 trouser pixels in the right forearm's part (6-11 % of the arm's
 * area; now 15 whatever the length), and 5.2, 8.3 and 10.6 % stray after the raise (now 0.0 %).
 */
class HandsOnHipsTest {
    static RiggedCharacter character(HandsOnHipsFigure f) {
        return RiggedCharacter.bind(f.picture, f.rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, 8, 16, 24})
    void aHandBoneThatRunsOntoTheTrousersTakesNoneOfThem(double overshoot) {
        HandsOnHipsFigure f = HandsOnHipsFigure.draw(overshoot);
        PartMap map = Parts.map(character(f));
        PartGroups g = map.groups();
        int area = 0;
        for (boolean a : f.armR) {
            area += a ? 1 : 0;
        }
        for (String side : new String[]{"l", "r"}) {
            int forearm = g.partOf(f.rig.indexOf("lower_arm_" + side));
            int taken = 0;
            for (int i = 0; i < f.trousers.length; i++) {
                taken += f.trousers[i] && map.labels()[i] == forearm ? 1 : 0;
            }
            assertTrue(taken <= 0.02 * area, "hand bone " + overshoot + " px too long: " + taken + " trouser pixels in the "
                    + side + " forearm's part (arm " + area + " px)");
        }
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, 16})
    void raisingTheArmLeavesTheTrousersWithParts(double overshoot) {
        GlTestSupport.assumeGl();
        HandsOnHipsFigure f = HandsOnHipsFigure.draw(overshoot);
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            double none = stray(r, f, false), parts = stray(r, f, true);
            assertTrue(parts <= 0.05, "hand bone " + overshoot + " px too long: stray with parts " + parts);
            assertTrue(none > 0.10, "hand bone " + overshoot + " px too long: without parts the body is dragged along ("
                    + none + "), or the case shows nothing");
        }
    }

    /** Stray pixels after raising the right arm to 330 degrees, as a share of the arm's area (as in {@link ArmRaise}). */
    private static double stray(OffscreenRenderer r, HandsOnHipsFigure f, boolean withParts) {
        RiggedCharacter c = character(f);
        return ArmRaise.raise(r, c, withParts ? PartedCharacter.of(c, Parts.map(c)) : null, f.armR, 330).stray();
    }
}
