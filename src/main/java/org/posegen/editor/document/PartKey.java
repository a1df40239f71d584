package org.posegen.editor.document;

import java.awt.image.BufferedImage;

import org.posegen.skeleton.SkeletonData;

/**
 * What a part map edited by hand was made for: the picture and the rest rig, both by identity (a
 * rig edit makes a new rig object, and its undo brings the old object back, with its edited map).
 */
public record PartKey(BufferedImage picture, SkeletonData rig) {
    @Override
    public boolean equals(Object o) {
        return o instanceof PartKey k && k.picture == picture && k.rig == rig;
    }

    @Override
    public int hashCode() {
        return System.identityHashCode(picture) * 31 + System.identityHashCode(rig);
    }
}
