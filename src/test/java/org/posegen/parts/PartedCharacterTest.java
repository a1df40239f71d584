package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.mesh.CanvasMesh;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;

/** Part meshes, their skinning and their textures, without rendering (the structural properties on every figure: {@link PartStructureTest}). */
class PartedCharacterTest {
    static RiggedCharacter character(int variant) {
        return variant < 0 ? PartMapTest.defaultCharacter() : PartMapTest.figure(HangingArmFigure.draw(variant));
    }

    static Pose raiseRightArm(RiggedCharacter c, double angle) {
        return new Pose("raise", Map.of("upper_arm_r", angle, "lower_arm_l", 200.0, "upper_leg_l", 250.0));
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 0, 1, 2})
    void raisingTheArmDoesNotMoveTheTorsoAwayFromTheShoulder(int variant) {
        RiggedCharacter c = character(variant);
        PartedCharacter pc = PartedCharacter.of(c);
        PartGroups g = pc.map().groups();
        int arm = g.partOf(c.rig().indexOf("upper_arm_r"));
        double r = pc.map().bandRadius(arm);
        double[] j = g.joint(arm);
        c.applyPose(new Pose("raise", Map.of("upper_arm_r", variant < 0 ? 60.0 : 330.0)));
        pc.deform();
        CanvasMesh torso = pc.mesh(0);
        float[] rest = torso.restPositions(), pos = pc.positions(0);
        int far = 0;
        for (int v = 0; v < torso.vertexCount(); v++) {
            if (Math.hypot(rest[2 * v] - j[0], rest[2 * v + 1] - j[1]) >= 2 * r) {
                far++;
                assertEquals(rest[2 * v], pos[2 * v], 1e-3, "torso vertex " + v + " moved");
                assertEquals(rest[2 * v + 1], pos[2 * v + 1], 1e-3, "torso vertex " + v + " moved");
            }
        }
        assertTrue(far > 100);
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2})
    void theTorsoContinuesUnderTheHangingArm(int variant) {
        HangingArmFigure f = HangingArmFigure.draw(variant);
        PartedCharacter pc = PartedCharacter.of(PartMapTest.figure(f));
        int covered = 0, filled = 0;
        for (int i = 0; i < f.torso.length; i++) {
            if (f.torso[i] && f.armR[i] && (f.picture.getRGB(i % f.width, i / f.width) >>> 24) == 255) {
                covered++;
                filled += pc.layers().isHidden(0, i % f.width, i / f.width) ? 1 : 0;
            }
        }
        assertTrue(covered > 500);
        assertTrue(filled >= 0.85 * covered, "torso under the arm filled: " + filled + " of " + covered);
    }
}
