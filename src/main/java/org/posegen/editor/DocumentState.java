package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.nio.file.Path;

import org.posegen.mesh.CanvasMesh;
import org.posegen.scene.BindSettings;
import org.posegen.skeleton.SkeletonData;

/**
 * Everything a document is made of: the picture (TYPE_INT_ARGB) and the file it came from (null if
 * none), its canvas mesh, the rest rig, the skinning settings and the pose as local rotations.
 */
public record DocumentState(BufferedImage picture, Path picturePath, CanvasMesh mesh, SkeletonData rig,
                            BindSettings settings, double[] rotations) {
    public DocumentState {
        rotations = rotations.clone();
        if (rotations.length != rig.boneCount()) {
            throw new IllegalArgumentException("rotations has " + rotations.length + " values, needs " + rig.boneCount());
        }
        if (mesh.pictureWidth() != picture.getWidth() || mesh.pictureHeight() != picture.getHeight()) {
            throw new IllegalArgumentException("mesh is for a " + mesh.pictureWidth() + "x" + mesh.pictureHeight()
                    + " picture, the picture is " + picture.getWidth() + "x" + picture.getHeight());
        }
    }

    /** The rest pose. */
    public static double[] restRotations(SkeletonData rig) {
        return new double[rig.boneCount()];
    }
}
