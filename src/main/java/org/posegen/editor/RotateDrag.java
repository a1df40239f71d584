package org.posegen.editor;

import org.posegen.editor.document.Document;
import org.posegen.editor.edit.RotateBoneEdit;
import org.posegen.math.Angles;
import org.posegen.skeleton.LocalPose;

/**
 * A bone turned live (pose mode, the rotate tools' drag): the pose being turned lives in
 * {@link #rotations()}, the document keeps its pose until {@link #finish} returns the one edit.
 * Allocation free while dragging.
 */
public final class RotateDrag implements PoseDrag {
    private final int bone;
    private final double[] rotations;
    private double radians;

    /** Starts turning {@code bone} from the pose {@code start}. */
    public RotateDrag(LocalPose start, int bone) {
        if (bone < 0 || bone >= start.boneCount()) {
            throw new IllegalArgumentException("no bone " + bone + " (the pose has " + start.boneCount() + ")");
        }
        this.bone = bone;
        this.rotations = start.toArray();
    }

    public int bone() {
        return bone;
    }

    /** Turns the bone further by {@code r} radians (counter-clockwise on screen). */
    public void rotate(double r) {
        rotations[bone] = Angles.shortestRotation(0, rotations[bone] + r);
        radians += r;
    }

    /** How far the drag has turned its bone, radians. */
    public double radians() {
        return radians;
    }

    /** The pose as turned now, local rotations by bone; the live array, do not modify. */
    @Override
    public double[] rotations() {
        return rotations;
    }

    /** The one edit the drag makes on {@code doc} (still in its pose from the start), or null when it turned back to the start. */
    public RotateBoneEdit finish(Document doc) {
        return radians == 0 ? null : RotateBoneEdit.dragged(doc, bone, radians, LocalPose.of(rotations));
    }
}
