package org.posegen.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.posegen.testutil.TestRigs;

class SkeletonDataTest {

    private static SkeletonException invalid(BoneSpec... bones) {
        return assertThrows(SkeletonException.class, () -> SkeletonData.of("t", List.of(bones)));
    }

    @Test
    void bipedIsValidAndTraversedParentFirst() {
        SkeletonData s = TestRigs.biped();
        assertEquals(19, s.boneCount());
        assertEquals(0, s.root());
        for (int k = 0; k < s.boneCount(); k++) {
            int b = s.preorder(k);
            int p = s.bone(b).parent();
            if (p >= 0) {
                assertTrue(s.preorderPosition(p) < k, "parent before child");
            }
        }
        assertEquals(19, s.subtreeSize(0));
        int upperArm = s.indexOf("upper_arm_r");
        assertEquals(3, s.subtreeSize(upperArm));
        assertTrue(s.isInSubtree(upperArm, s.indexOf("hand_r")));
        assertTrue(!s.isInSubtree(upperArm, s.indexOf("hand_l")));
    }

    @Test
    void twoRootsAreRefused() {
        SkeletonException e = invalid(new BoneSpec("a", null, 0, 0, 1, 0), new BoneSpec("b", null, 0, 0, 0, 1));
        assertEquals("b", e.boneName());
        assertTrue(e.getMessage().contains("root"), e.getMessage());
    }

    @Test
    void unknownParentIsRefused() {
        SkeletonException e = invalid(new BoneSpec("a", null, 0, 0, 1, 0), new BoneSpec("b", "ghost", 1, 0, 2, 0));
        assertEquals("b", e.boneName());
        assertTrue(e.getMessage().contains("ghost"), e.getMessage());
    }

    @Test
    void cycleIsRefused() {
        SkeletonException e = invalid(new BoneSpec("r", null, 0, 0, 1, 0),
                new BoneSpec("a", "b", 1, 0, 2, 0), new BoneSpec("b", "a", 2, 0, 3, 0));
        assertTrue(e.getMessage().contains("cycle"), e.getMessage());
        SkeletonException noRoot = invalid(new BoneSpec("a", "b", 1, 0, 2, 0), new BoneSpec("b", "a", 2, 0, 3, 0));
        assertTrue(noRoot.getMessage().contains("cycle"), noRoot.getMessage());
        SkeletonException self = invalid(new BoneSpec("r", null, 0, 0, 1, 0), new BoneSpec("a", "a", 1, 0, 2, 0));
        assertEquals("a", self.boneName());
    }

    @Test
    void duplicateNamesAreRefused() {
        SkeletonException e = invalid(new BoneSpec("a", null, 0, 0, 1, 0), new BoneSpec("a", "a", 1, 0, 2, 0));
        assertEquals("a", e.boneName());
        assertTrue(e.getMessage().contains("more than one"), e.getMessage());
    }

    @Test
    void zeroLengthBoneIsRefused() {
        SkeletonException e = invalid(new BoneSpec("a", null, 0, 0, 1, 0), new BoneSpec("b", "a", 1, 0, 1, 0));
        assertEquals("b", e.boneName());
        assertTrue(e.getMessage().contains("zero length"), e.getMessage());
    }

    @Test
    void emptyAndBadReachAreRefused() {
        invalid();
        SkeletonException e = invalid(new BoneSpec("a", null, 0, 0, 1, 0, -2, null));
        assertTrue(e.getMessage().contains("reach"), e.getMessage());
    }
}
