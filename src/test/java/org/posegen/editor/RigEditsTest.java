package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;

import org.junit.jupiter.api.Test;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.TestRigs;

class RigEditsTest {
    private final SkeletonData rig = TestRigs.biped();

    @Test
    void jointsShareCoincidentEnds() {
        Joints j = Joints.of(rig);
        int spineEnd = j.jointOf(rig.indexOf("spine"), true);
        assertEquals(spineEnd, j.jointOf(rig.indexOf("neck"), false));
        assertEquals(spineEnd, j.jointOf(rig.indexOf("shoulder_l"), false));
        assertEquals(spineEnd, j.jointOf(rig.indexOf("shoulder_r"), false));
        assertEquals(4, j.ends(spineEnd).length);
        assertEquals(rig.indexOf("neck"), j.primaryBone(spineEnd));
        int hand = j.jointOf(rig.indexOf("hand_l"), true);
        assertEquals("end of hand_l", j.describe(hand, rig));
        // 19 bones: one joint per bone start that is not shared, plus the leaf ends.
        assertEquals(20, j.count());
    }

    @Test
    void localRotationsRoundTripThroughASkeleton() {
        Skeleton s = new Skeleton(rig);
        s.rotate(rig.indexOf("spine"), 0.2);
        s.rotate(rig.indexOf("upper_arm_l"), -1.1);
        s.rotate(rig.indexOf("lower_arm_l"), 2.5);
        double[] r = PoseMath.capture(s, new double[rig.boneCount()]);
        assertEquals(0.2, r[rig.indexOf("spine")], 1e-12);
        assertEquals(-1.1, r[rig.indexOf("upper_arm_l")], 1e-12);
        assertEquals(2.5, r[rig.indexOf("lower_arm_l")], 1e-12);
        Skeleton t = new Skeleton(rig);
        for (int i = 0; i < 100; i++) { // no drift when a pose is applied again and again
            PoseMath.apply(t, r);
            r = PoseMath.capture(t, r);
        }
        for (int b = 0; b < rig.boneCount(); b++) {
            assertEquals(s.endX(b), t.endX(b), 1e-9);
            assertEquals(s.endY(b), t.endY(b), 1e-9);
        }
    }

    @Test
    void storedPoseBecomesLocalRotationsAndBack() {
        Pose p = new Pose("p", Map.of("upper_arm_r", 40.0, "lower_arm_r", 95.0));
        double[] r = PoseMath.rotationsFor(rig, p);
        Pose back = PoseMath.toPose("p", rig, r);
        assertEquals(40.0, back.anglesDegrees().get("upper_arm_r"), 1e-3);
        assertEquals(95.0, back.anglesDegrees().get("lower_arm_r"), 1e-3);
        assertTrue(PoseMath.isRest(new double[3]));
        assertFalse(PoseMath.isRest(r));
    }

    @Test
    void interpolationTakesTheShortestWay() {
        double[] out = new double[1];
        PoseMath.interpolate(new double[]{Math.toRadians(170)}, new double[]{Math.toRadians(-170)}, 0.5, out);
        assertEquals(180, Math.toDegrees(out[0]), 1e-9);
    }

    @Test
    void placingMapsOneBoxOntoAnother() {
        SkeletonData placed = RigEdits.placeOver(rig, new double[]{0, 0, 400, 500}, new double[]{100, 50, 300, 550});
        assertEquals(100 + 200 * 0.5, placed.bone(0).startX(), 1e-9);
        assertEquals(50 + 260, placed.bone(0).startY(), 1e-9);
        assertTrue(RigEdits.sameGeometry(rig, RigEdits.rename(rig, 3, "x")));
        assertFalse(RigEdits.sameGeometry(rig, placed));
    }

    @Test
    void translateMovesTheSubtreeOnly() {
        double[] from = RigEdits.positions(rig, new double[4 * rig.boneCount()]);
        double[] out = new double[from.length];
        RigEdits.translateSubtree(rig, rig.indexOf("hip_r"), from, 1, 2, out);
        for (int b = 0; b < rig.boneCount(); b++) {
            boolean moved = rig.isInSubtree(rig.indexOf("hip_r"), b);
            assertArrayEquals(new double[]{from[4 * b] + (moved ? 1 : 0), from[4 * b + 1] + (moved ? 2 : 0)},
                    new double[]{out[4 * b], out[4 * b + 1]}, 1e-12, rig.bone(b).name());
        }
    }
}
