package org.posegen.editor;

import org.posegen.skeleton.SkeletonData;

/**
 * A snapshot of the skeleton part of a document, held by undoable edits: the rest rig, the pose as
 * local rotations (see {@link PoseMath}) and the selected bone.
 */
record RigState(SkeletonData rig, double[] rotations, int selected) {
    RigState {
        rotations = rotations.clone();
        if (rotations.length != rig.boneCount()) {
            throw new IllegalArgumentException("rotations has " + rotations.length + " values, needs " + rig.boneCount());
        }
    }
}
