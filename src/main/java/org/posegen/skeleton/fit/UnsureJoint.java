package org.posegen.skeleton.fit;

/**
 * A joint an automatic fit was unsure of, and where it put it: the end (or, {@code start} true,
 * the start) of bone {@code bone}, at ({@code x}, {@code y}) in picture pixels. Saved in a project
 * so the joints still to check are marked again when it is reopened.
 */
public record UnsureJoint(String bone, boolean start, double x, double y) {
    /** What a person calls the joint ("left knee"): the biped's label, or the bone's end for another bone. */
    public String label() {
        int b = Biped.BONES.indexOf(bone);
        if (b < 0) {
            return (start ? "start of " : "end of ") + bone;
        }
        return Biped.JOINT_LABELS.get(start ? Biped.startJoint(b) : b + 1);
    }
}
