package org.posegen.editor;

import java.util.Arrays;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.RigState;
import org.posegen.editor.edit.RigChangeEdit;
import org.posegen.skeleton.Joints;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonEdits;

/**
 * A fitting drag (fit mode): a control point dragged (every bone end at it follows, so a joint never
 * tears) or a bone dragged by its middle (with its whole subtree). The rig being dragged lives in
 * {@link #work()}, flat {@code startX startY endX endY} per bone in picture pixels; the document is
 * changed once, by the one edit {@link #finish} returns. Allocation free while dragging.
 *
 * <p>With {@link #within} limits (the picture plus a margin, {@link #pictureLimits}), a dragged
 * joint or bone stays inside them: a joint far outside the picture fits nothing there and would
 * stretch the rig's reach. What already lies outside when the drag starts may stay where it is.
 */
public final class FitDrag {
    private final SkeletonData rig;
    private final int target;
    private final int[] ends;
    private final double[] from;
    private final double[] work;
    private double dx;
    private double dy;
    /** Where the dragged joint, or the dragged subtree's bone ends, may go: minX, minY, maxX, maxY. */
    private double[] limits = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.POSITIVE_INFINITY};
    /** The box around what is dragged when the drag begins: minX, minY, maxX, maxY. */
    private final double[] start = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};

    /** The margin around the picture a dragged joint may reach, as a fraction of the picture's longer side. */
    public static final double MARGIN = 0.25;

    private FitDrag(SkeletonData rig, int target, int[] ends) {
        this.rig = rig;
        this.target = target;
        this.ends = ends;
        this.from = rig.restSegments(new double[4 * rig.boneCount()]);
        this.work = from.clone();
        if (ends != null) {
            int e = ends[0], o = 4 * (e / 2) + ((e & 1) == 1 ? 2 : 0);
            include(from[o], from[o + 1]);
        } else {
            int first = rig.preorderPosition(target);
            for (int k = first, end = first + rig.subtreeSize(target); k < end; k++) {
                int b = rig.preorder(k);
                include(from[4 * b], from[4 * b + 1]);
                include(from[4 * b + 2], from[4 * b + 3]);
            }
        }
    }

    private void include(double x, double y) {
        start[0] = Math.min(start[0], x);
        start[1] = Math.min(start[1], y);
        start[2] = Math.max(start[2], x);
        start[3] = Math.max(start[3], y);
    }

    /** The picture of {@code width} x {@code height} pixels plus {@link #MARGIN}: minX, minY, maxX, maxY. */
    public static double[] pictureLimits(int width, int height) {
        double m = MARGIN * Math.max(width, height);
        return new double[]{-m, -m, width + m, height + m};
    }

    /** Keeps the drag within {@code box} (minX, minY, maxX, maxY); returns this drag. */
    public FitDrag within(double[] box) {
        limits = box.clone();
        return this;
    }

    /** Starts dragging control point {@code joint} of {@code joints} (the rig's). */
    public static FitDrag joint(SkeletonData rig, Joints joints, int joint) {
        if (joint < 0 || joint >= joints.count()) {
            throw new IllegalArgumentException("no joint " + joint + " (there are " + joints.count() + ")");
        }
        return new FitDrag(rig, joint, joints.ends(joint));
    }

    /** Starts dragging bone {@code bone} by its middle. */
    public static FitDrag bone(SkeletonData rig, int bone) {
        if (bone < 0 || bone >= rig.boneCount()) {
            throw new IllegalArgumentException("no bone " + bone + " (the rig has " + rig.boneCount() + ")");
        }
        return new FitDrag(rig, bone, null);
    }

    /** True for a control point drag, false for a bone drag. */
    public boolean isJoint() {
        return ends != null;
    }

    /**
     * Moves the dragged joint to (x, y). A move that would give a bone zero length is ignored.
     *
     * @return whether the joint moved
     */
    public boolean moveJointTo(double x, double y) {
        if (!isJoint()) {
            throw new IllegalStateException("a bone drag has no joint to move");
        }
        return SkeletonEdits.moveEnds(work, ends, clamp(x, 0), clamp(y, 1));
    }

    /** Moves the dragged bone and its subtree to (dx, dy) picture pixels from where the drag began. */
    public void moveBoneBy(double x, double y) {
        if (isJoint()) {
            throw new IllegalStateException("a joint drag moves its joint, not a bone");
        }
        // the subtree's box moved by (x, y) stays within the limits (or no farther out than it began)
        dx = Math.max(Math.min(0, limits[0] - start[0]), Math.min(Math.max(0, limits[2] - start[2]), x));
        dy = Math.max(Math.min(0, limits[1] - start[1]), Math.min(Math.max(0, limits[3] - start[3]), y));
        SkeletonEdits.translateSubtree(rig, target, from, dx, dy, work);
    }

    /** Coordinate {@code v} on axis {@code axis} (0 x, 1 y) within the limits, or no farther out than the joint began. */
    private double clamp(double v, int axis) {
        double lo = Math.min(limits[axis], start[axis]), hi = Math.max(limits[axis + 2], start[axis + 2]);
        return Math.max(lo, Math.min(hi, v));
    }

    /** The dragged rig's bone positions as they are now; the live array, do not modify. */
    public double[] work() {
        return work;
    }

    /**
     * The one edit the drag makes, or null when it ended where it began.
     *
     * @param joints the control points of the rig the drag started on (for the edit's name)
     * @param before the document's rig state when the drag began
     */
    public RigChangeEdit finish(Document doc, Joints joints, RigState before) {
        if (Arrays.equals(from, work)) {
            return null;
        }
        SkeletonData after = SkeletonEdits.withPositions(rig, work);
        RigState a = new RigState(after, before.pose(), before.selected());
        return isJoint()
                ? RigChangeEdit.moveJoint(doc, joints.describe(target, rig), before, a)
                : RigChangeEdit.moveBone(doc, rig.bone(target).name(), dx, dy, before, a);
    }
}
