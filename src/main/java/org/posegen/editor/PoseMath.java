package org.posegen.editor;

import org.posegen.math.Angles;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;

/**
 * The editor keeps a pose as <em>local rotations</em>: for every bone, the angle in radians
 * (counter-clockwise on screen) it is turned relative to its parent, beyond its rest angle. The rest
 * pose is all zeros. Unlike absolute angles, local rotations survive refitting the skeleton: a
 * raised arm stays raised after its rest position moved. Static, allocation free unless a method
 * says otherwise.
 */
public final class PoseMath {
    private PoseMath() {
    }

    /**
     * Poses {@code skeleton} with local rotations: back to rest, then, from the root to the leaves,
     * each bone with its subtree turned by its rotation about its current start.
     */
    public static void apply(Skeleton skeleton, double[] rotations) {
        SkeletonData d = skeleton.data();
        if (rotations.length != d.boneCount()) {
            throw new IllegalArgumentException("rotations has " + rotations.length + " values, needs " + d.boneCount());
        }
        skeleton.setToRest();
        for (int k = 0; k < d.boneCount(); k++) {
            int b = d.preorder(k);
            skeleton.rotate(b, rotations[b]);
        }
    }

    /** The local rotations of a posed skeleton, each in (-pi, pi], into {@code out}. */
    public static double[] capture(Skeleton skeleton, double[] out) {
        SkeletonData d = skeleton.data();
        for (int b = 0; b < d.boneCount(); b++) {
            double world = skeleton.transform(b).rotation();
            int p = d.bone(b).parent();
            double parent = p < 0 ? 0 : skeleton.transform(p).rotation();
            out[b] = Angles.shortestRotation(0, world - parent);
        }
        return out;
    }

    /**
     * The local rotations of a stored pose applied to the rest pose (bones the pose does not list
     * ride along with their parents). Allocates.
     *
     * @throws org.posegen.skeleton.SkeletonException when the pose names a bone the rig lacks
     */
    public static double[] rotationsFor(SkeletonData rig, Pose pose) {
        Skeleton s = new Skeleton(rig);
        s.setAngles(pose.resolve(rig));
        return capture(s, new double[rig.boneCount()]);
    }

    /** The pose, as absolute angles of every bone, that local rotations give. Allocates. */
    public static Pose toPose(String name, SkeletonData rig, double[] rotations) {
        Skeleton s = new Skeleton(rig);
        apply(s, rotations);
        return Pose.capture(name, s);
    }

    /** Each rotation moved the shortest way from {@code from} to {@code to} by fraction {@code t}, into {@code out}. */
    public static void interpolate(double[] from, double[] to, double t, double[] out) {
        for (int b = 0; b < out.length; b++) {
            out[b] = from[b] + t * Angles.shortestRotation(from[b], to[b]);
        }
    }

    /** True if every rotation is (almost) zero: the rest pose. */
    public static boolean isRest(double[] rotations) {
        for (double r : rotations) {
            if (Math.abs(r) > 1e-9) {
                return false;
            }
        }
        return true;
    }

    /** Rotations of bones of {@code from} carried over by name to {@code to}; others 0. Allocates. */
    public static double[] remapByName(SkeletonData from, double[] rotations, SkeletonData to) {
        double[] r = new double[to.boneCount()];
        for (int b = 0; b < to.boneCount(); b++) {
            int old = from.indexOf(to.bone(b).name());
            r[b] = old >= 0 ? rotations[old] : 0;
        }
        return r;
    }
}
