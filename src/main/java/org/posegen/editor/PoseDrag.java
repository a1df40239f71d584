package org.posegen.editor;

/**
 * A drag that poses the character live ({@link RotateDrag}, {@link IkDrag}): the pose it shows,
 * as local rotations by bone, while the document keeps its pose until the drag ends in one edit.
 */
interface PoseDrag {
    /** The pose as dragged now, local rotations by bone, radians; the live array, do not modify. */
    double[] rotations();
}
