package org.posegen.skeleton;

import org.posegen.math.Affine2;
import org.posegen.math.Angles;

/**
 * A posed instance of a {@link SkeletonData}. For every bone it keeps the rigid motion from the rest
 * pose to the current pose (its world transform, in picture pixels); current bone positions are the
 * rest positions moved by it. Rotating a bone turns its whole subtree about the bone's current
 * start, so children follow and joints never tear. Angles are radians, counter-clockwise on screen.
 */
public final class Skeleton {
    private final SkeletonData data;
    private final Affine2[] world;
    private final Affine2 scratch = new Affine2();

    public Skeleton(SkeletonData data) {
        this.data = data;
        this.world = new Affine2[data.boneCount()];
        for (int i = 0; i < world.length; i++) {
            world[i] = new Affine2();
        }
    }

    public SkeletonData data() {
        return data;
    }

    /** Back to the rest pose: every transform the identity. */
    public void setToRest() {
        for (Affine2 a : world) {
            a.idt();
        }
    }

    /** The rest-to-current motion of bone {@code b}; the live object, do not modify. */
    public Affine2 transform(int b) {
        return world[b];
    }

    public double startX(int b) {
        BoneData d = data.bone(b);
        return world[b].applyX(d.startX(), d.startY());
    }

    public double startY(int b) {
        BoneData d = data.bone(b);
        return world[b].applyY(d.startX(), d.startY());
    }

    public double endX(int b) {
        BoneData d = data.bone(b);
        return world[b].applyX(d.endX(), d.endY());
    }

    public double endY(int b) {
        BoneData d = data.bone(b);
        return world[b].applyY(d.endX(), d.endY());
    }

    /** The current screen angle of bone {@code b} in [0, 2pi). */
    public double angle(int b) {
        return Angles.boneAngle(startX(b), startY(b), endX(b), endY(b));
    }

    /** Current angles of all bones, radians, into a new array. */
    public double[] angles() {
        double[] a = new double[world.length];
        for (int b = 0; b < a.length; b++) {
            a[b] = angle(b);
        }
        return a;
    }

    /** Turns bone {@code b} and its subtree by {@code radians} about the bone's current start. */
    public void rotate(int b, double radians) {
        if (radians == 0) {
            return;
        }
        scratch.setRotationAbout(startX(b), startY(b), radians);
        int first = data.preorderPosition(b);
        int end = first + data.subtreeSize(b);
        for (int k = first; k < end; k++) {
            world[data.preorder(k)].preMul(scratch);
        }
    }

    /** Turns bone {@code b} (with its subtree) the shortest way to the absolute angle {@code radians}. */
    public void setAngle(int b, double radians) {
        rotate(b, Angles.shortestRotation(angle(b), radians));
    }

    /**
     * Sets absolute angles strictly from the root to the leaves, each the shortest way; a NaN entry
     * leaves that bone unturned (it rides along with its parent).
     */
    public void setAngles(double[] radians) {
        if (radians.length != world.length) {
            throw new IllegalArgumentException("angles has " + radians.length + " values, needs " + world.length);
        }
        for (int k = 0; k < world.length; k++) {
            int b = data.preorder(k);
            if (!Double.isNaN(radians[b])) {
                setAngle(b, radians[b]);
            }
        }
    }

    /** Copies all transforms from another instance of the same skeleton data. */
    public void set(Skeleton other) {
        if (other.world.length != world.length) {
            throw new IllegalArgumentException("other skeleton has " + other.world.length + " bones, needs " + world.length);
        }
        for (int b = 0; b < world.length; b++) {
            world[b].set(other.world[b]);
        }
    }

    /**
     * Writes the transforms as six doubles per bone ({@code m00 m01 tx m10 m11 ty}) into {@code out}
     * (length {@code 6 * boneCount}), the form the deformer reads.
     */
    public void writeTransforms(double[] out) {
        for (int b = 0; b < world.length; b++) {
            Affine2 a = world[b];
            int o = 6 * b;
            out[o] = a.m00;
            out[o + 1] = a.m01;
            out[o + 2] = a.tx;
            out[o + 3] = a.m10;
            out[o + 4] = a.m11;
            out[o + 5] = a.ty;
        }
    }

    /** Current bone segments, x0 y0 x1 y1 per bone, into {@code out} (length {@code 4 * boneCount}). */
    public float[] writeSegments(float[] out) {
        for (int b = 0; b < world.length; b++) {
            out[4 * b] = (float) startX(b);
            out[4 * b + 1] = (float) startY(b);
            out[4 * b + 2] = (float) endX(b);
            out[4 * b + 3] = (float) endY(b);
        }
        return out;
    }
}
