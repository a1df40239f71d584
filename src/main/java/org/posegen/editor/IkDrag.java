package org.posegen.editor;

import java.util.Arrays;

import org.posegen.editor.document.Document;
import org.posegen.editor.edit.PoseEdit;
import org.posegen.skeleton.Ik;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;

/**
 * A limb dragged by the end of one of its bones (pose mode, the IK tool): each step poses the
 * start pose again and places the end of the bone at the pointer by inverse kinematics, turning
 * the bone and its parent (two-bone IK, the bend keeping its side) or a longer chain of ancestors
 * ({@link Ik}). The pose being dragged lives in {@link #rotations()}; the document keeps its pose
 * until {@link #finish} returns the one edit. Points are picture pixels. Allocation free while
 * dragging two bones.
 */
public final class IkDrag implements PoseDrag {
    private final int bone;
    private final int chain;
    private final String boneName;
    private final double[] start;
    private final double[] rotations;
    private final Skeleton skeleton;
    private final double endX;
    private final double endY;

    /**
     * Starts dragging the end of {@code bone} from the pose {@code from}.
     *
     * @param chain bones to turn, counted from {@code bone} towards the root (2 for a limb); fewer
     *              when the bone has fewer ancestors
     */
    public IkDrag(SkeletonData rig, LocalPose from, int bone, int chain) {
        if (bone < 0 || bone >= rig.boneCount() || from.boneCount() != rig.boneCount()) {
            throw new IllegalArgumentException("no bone " + bone + " (the rig has " + rig.boneCount() + ")");
        }
        int depth = 1;
        for (int p = rig.bone(bone).parent(); p >= 0 && depth < chain; p = rig.bone(p).parent()) {
            depth++;
        }
        this.bone = bone;
        this.chain = Math.max(1, Math.min(chain, depth));
        this.boneName = rig.bone(bone).name();
        this.start = from.toArray();
        this.rotations = start.clone();
        this.skeleton = new Skeleton(rig);
        from.applyTo(skeleton);
        this.endX = skeleton.endX(bone);
        this.endY = skeleton.endY(bone);
    }

    public int bone() {
        return bone;
    }

    /** Bones the drag turns. */
    public int chain() {
        return chain;
    }

    /** Where the end of the bone was when the drag began, picture pixels. */
    public double startEndX() {
        return endX;
    }

    public double startEndY() {
        return endY;
    }

    /** Places the end of the bone at (x, y), or as near as the chain reaches, from the start pose. */
    public void reachTo(double x, double y) {
        LocalPose.apply(skeleton, start);
        if (chain == 2) {
            Ik.twoBone(skeleton, bone, x, y);
        } else {
            Ik.chain(skeleton, bone, chain, x, y);
        }
        LocalPose.capture(skeleton, rotations);
    }

    /** Where the end of the bone is now. */
    public double endX() {
        return skeleton.endX(bone);
    }

    public double endY() {
        return skeleton.endY(bone);
    }

    @Override
    public double[] rotations() {
        return rotations;
    }

    /** The one edit the drag makes on {@code doc} (still in its pose from the start), or null when the pose did not change. */
    public PoseEdit finish(Document doc) {
        if (Arrays.equals(rotations, doc.pose().toArray())) {
            return null;
        }
        return new PoseEdit(doc, "Reach with " + boneName + " (IK, " + chain + " bones)", LocalPose.of(rotations));
    }
}
