package org.posegen.skeleton;

/**
 * A bone as written by hand or read from a file, referring to its parent by name (null for the
 * root); {@link SkeletonData#of} validates a list of these into a skeleton.
 *
 * @param reach skinning reach multiplier, or NaN for the default 1
 * @param order draw order, or null for the default (its position in the list)
 */
public record BoneSpec(String name, String parent, double startX, double startY, double endX, double endY,
                       double reach, Integer order) {

    public BoneSpec(String name, String parent, double startX, double startY, double endX, double endY) {
        this(name, parent, startX, startY, endX, endY, Double.NaN, null);
    }
}
