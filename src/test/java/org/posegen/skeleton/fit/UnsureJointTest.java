package org.posegen.skeleton.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** What an unsure joint is called: a bone's start is the joint it starts at, not always the pelvis. */
class UnsureJointTest {
    @Test
    void eachBoneEndAndStartIsNamedAsThePersonCallsIt() {
        assertEquals("pelvis (spine start)", new UnsureJoint("spine", true, 0, 0).label());
        assertEquals("left wrist", new UnsureJoint("hand_l", true, 0, 0).label());
        assertEquals("left wrist", new UnsureJoint("lower_arm_l", false, 0, 0).label());
        assertEquals("pelvis (spine start)", new UnsureJoint("hip_r", true, 0, 0).label());
        assertEquals("right knee", new UnsureJoint("lower_leg_r", true, 0, 0).label());
        assertEquals("end of tail", new UnsureJoint("tail", false, 0, 0).label());
        assertEquals("start of tail", new UnsureJoint("tail", true, 0, 0).label());
    }
}
