package org.posegen.skeleton.fit;

import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/**
 * The 19-bone biped the fit produces (the default character's bone names, parents, draw orders and
 * reach) and its 20 joints: joint 0 is the spine's start (the pelvis) and joint {@code b + 1} is
 * the end of bone {@code b}. {@code _l} bones are on the picture's left.
 */
public final class Biped {
    /** Bone names in rig order. */
    public static final List<String> BONES = List.of("spine", "neck", "head",
            "shoulder_l", "upper_arm_l", "lower_arm_l", "hand_l",
            "shoulder_r", "upper_arm_r", "lower_arm_r", "hand_r",
            "hip_l", "upper_leg_l", "lower_leg_l", "foot_l",
            "hip_r", "upper_leg_r", "lower_leg_r", "foot_r");
    /** Joint names: "pelvis", then each bone's end by the bone's name. */
    public static final List<String> JOINTS;
    /** What a person would call each joint, for reports. */
    public static final List<String> JOINT_LABELS = List.of("pelvis (spine start)", "shoulder line middle",
            "chin (base of the head)", "top of the head",
            "left shoulder", "left elbow", "left wrist", "left hand tip",
            "right shoulder", "right elbow", "right wrist", "right hand tip",
            "left hip", "left knee", "left ankle", "left foot tip",
            "right hip", "right knee", "right ankle", "right foot tip");
    /** Joint count. */
    public static final int JOINT_COUNT = 20;
    private static final int[] PARENT = {-1, 0, 1, 0, 3, 4, 5, 0, 7, 8, 9, 0, 11, 12, 13, 0, 15, 16, 17};
    /** The joint each bone starts at. */
    private static final int[] START = {0, 1, 2, 1, 4, 5, 6, 1, 8, 9, 10, 0, 12, 13, 14, 0, 16, 17, 18};
    private static final int[] ORDER = {1, 1, 2, 1, 3, 3, 3, 1, 3, 3, 3, 0, 0, 0, 0, 0, 0, 0, 0};

    static {
        List<String> j = new ArrayList<>();
        j.add("pelvis");
        j.addAll(BONES);
        JOINTS = List.copyOf(j);
    }

    private Biped() {
    }

    /** The parent of bone {@code b} ({@link #BONES} index), -1 for the spine. */
    public static int parent(int b) {
        return PARENT[b];
    }

    /** The joint bone {@code b} starts at. */
    public static int startJoint(int b) {
        return START[b];
    }

    /** The joint on the other side of the body (the same joint for the spine, neck and head). */
    public static int mirrorJoint(int j) {
        if (j >= 4 && j < 8) {
            return j + 4;
        }
        if (j >= 8 && j < 12) {
            return j - 4;
        }
        if (j >= 12 && j < 16) {
            return j + 4;
        }
        if (j >= 16) {
            return j - 4;
        }
        return j;
    }

    /** The rig through the given joints (x, y per joint, picture pixels). @throws org.posegen.skeleton.SkeletonException for zero-length bones */
    public static SkeletonData rig(double[] joints) {
        List<BoneSpec> specs = new ArrayList<>();
        for (int b = 0; b < BONES.size(); b++) {
            int s = START[b], e = b + 1;
            specs.add(new BoneSpec(BONES.get(b), PARENT[b] < 0 ? null : BONES.get(PARENT[b]),
                    joints[2 * s], joints[2 * s + 1], joints[2 * e], joints[2 * e + 1],
                    b == 0 ? 1.5 : Double.NaN, ORDER[b]));
        }
        return SkeletonData.of("biped", specs);
    }

    /**
     * The 20 joints of a rig with the biped's bone names (x, y per joint).
     *
     * @throws IllegalArgumentException when a biped bone is missing
     */
    public static double[] joints(SkeletonData rig) {
        double[] j = new double[2 * JOINT_COUNT];
        for (int b = 0; b < BONES.size(); b++) {
            int i = rig.indexOf(BONES.get(b));
            if (i < 0) {
                throw new IllegalArgumentException("the rig has no bone '" + BONES.get(b) + "'");
            }
            var d = rig.bone(i);
            j[2 * (b + 1)] = d.endX();
            j[2 * (b + 1) + 1] = d.endY();
            if (b == 0) {
                j[0] = d.startX();
                j[1] = d.startY();
            }
        }
        return j;
    }
}
