package org.posegen.skeleton;

/** An invalid skeleton: the message names the offending bone and what is wrong with it. */
public final class SkeletonException extends IllegalArgumentException {
    private final String boneName;

    public SkeletonException(String boneName, String message) {
        super(boneName == null ? message : "bone '" + boneName + "': " + message);
        this.boneName = boneName;
    }

    /** The offending bone, or null when the fault is not one bone's. */
    public String boneName() {
        return boneName;
    }
}
