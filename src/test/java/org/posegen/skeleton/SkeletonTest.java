package org.posegen.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Map;
import java.util.Random;

import org.junit.jupiter.api.Test;
import org.posegen.testutil.TestRigs;

class SkeletonTest {

    @Test
    void rotatingABoneTurnsItsSubtreeAboutItsStart() {
        SkeletonData d = TestRigs.biped();
        Skeleton s = new Skeleton(d);
        int upper = d.indexOf("upper_arm_r");
        int lower = d.indexOf("lower_arm_r");
        int other = d.indexOf("upper_arm_l");
        double before = s.angle(lower);
        s.rotate(upper, Math.toRadians(30));
        assertEquals(d.bone(upper).startX(), s.startX(upper), 1e-9);
        assertEquals(d.bone(upper).startY(), s.startY(upper), 1e-9);
        assertEquals(Math.toDegrees(org.posegen.math.Angles.normalize(before + Math.toRadians(30))),
                Math.toDegrees(s.angle(lower)), 1e-9);
        // the joint between upper and lower arm stays joined
        assertEquals(s.endX(upper), s.startX(lower), 1e-9);
        assertEquals(s.endY(upper), s.startY(lower), 1e-9);
        // the other arm is untouched
        assertEquals(d.bone(other).endX(), s.endX(other), 1e-12);
    }

    @Test
    void poseSetsAbsoluteAnglesAndUnlistedBonesRideAlong() {
        SkeletonData d = TestRigs.biped();
        Skeleton s = new Skeleton(d);
        int upper = d.indexOf("upper_arm_r");
        int lower = d.indexOf("lower_arm_r");
        int hand = d.indexOf("hand_r");
        double relHand = s.angle(hand) - s.angle(lower);
        Pose wave = new Pose("wave", Map.of("upper_arm_r", 40.0, "lower_arm_r", 95.0));
        s.setAngles(wave.resolve(d));
        assertEquals(40.0, Math.toDegrees(s.angle(upper)), 1e-9);
        assertEquals(95.0, Math.toDegrees(s.angle(lower)), 1e-9);
        assertEquals(Math.toDegrees(relHand), Math.toDegrees(s.angle(hand) - s.angle(lower)), 1e-9);
    }

    @Test
    void childAngleSurvivesItsParentsTurnInTheSamePose() {
        // applied root to leaves: the parent's turn must not disturb the child's absolute angle
        SkeletonData d = TestRigs.biped();
        Skeleton s = new Skeleton(d);
        s.setAngles(new Pose("p", Map.of("lower_arm_l", 200.0, "upper_arm_l", 250.0, "spine", 80.0)).resolve(d));
        assertEquals(200.0, Math.toDegrees(s.angle(d.indexOf("lower_arm_l"))), 1e-9);
        assertEquals(250.0, Math.toDegrees(s.angle(d.indexOf("upper_arm_l"))), 1e-9);
        assertEquals(80.0, Math.toDegrees(s.angle(d.indexOf("spine"))), 1e-9);
    }

    @Test
    void unknownBoneInAPoseIsNamed() {
        SkeletonData d = TestRigs.biped();
        SkeletonException e = org.junit.jupiter.api.Assertions.assertThrows(SkeletonException.class,
                () -> new Pose("p", Map.of("tail", 10.0)).resolve(d));
        assertEquals("tail", e.boneName());
    }

    @Test
    void poseRoundTripReturnsToRestWithoutDrift() {
        SkeletonData d = TestRigs.biped();
        Skeleton s = new Skeleton(d);
        double[] rest = s.angles();
        Random r = new Random(7);
        for (int i = 0; i < 200; i++) {
            double[] a = new double[d.boneCount()];
            for (int b = 0; b < a.length; b++) {
                a[b] = r.nextDouble() * 2 * Math.PI;
            }
            s.setAngles(a);
            s.setAngles(rest);
        }
        for (int b = 0; b < d.boneCount(); b++) {
            assertEquals(d.bone(b).startX(), s.startX(b), 1e-9);
            assertEquals(d.bone(b).startY(), s.startY(b), 1e-9);
            assertEquals(d.bone(b).endX(), s.endX(b), 1e-9);
            assertEquals(d.bone(b).endY(), s.endY(b), 1e-9);
        }
    }

    @Test
    void interpolationStartsAtTheStartEndsAtTheTargetAndTakesTheShortWay() {
        SkeletonData d = TestRigs.biped();
        Skeleton s = new Skeleton(d);
        int upper = d.indexOf("upper_arm_r"); // rest angle about 354 degrees
        double[] target = new Pose("t", Map.of("upper_arm_r", 20.0)).resolve(d);
        PoseInterpolator in = new PoseInterpolator(s, target);
        double rest = Math.toDegrees(s.angle(upper));
        assertEquals(rest, Math.toDegrees(in.anglesAt(0)[upper]), 1e-9);
        assertEquals(20.0, Math.toDegrees(in.anglesAt(1)[upper]), 1e-9);
        double mid = Math.toDegrees(in.anglesAt(0.5)[upper]);
        double expected = ((rest + (20.0 + 360 - rest) / 2) % 360);
        assertEquals(expected, mid, 1e-9); // through 0, not the long way round
        assertEquals(0.0, PoseInterpolator.frameParameter(1, 5));
        assertEquals(1.0, PoseInterpolator.frameParameter(5, 5));
    }
}
