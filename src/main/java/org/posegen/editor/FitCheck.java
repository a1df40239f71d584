package org.posegen.editor;

import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.Joints;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.FitResult;
import org.posegen.skeleton.fit.UnsureJoint;

/**
 * The joints an automatic fit was unsure of (confidence below {@link FitResult#UNSURE}) and where
 * it put them. A joint is still to check while a bone end of its name is where the fit put it: once
 * the user has moved it, it has been checked; undoing the move makes it one to check again.
 * Immutable; positions in picture pixels.
 */
public final class FitCheck {
    /** No joint to check (nothing fitted, or a fit sure of every joint). */
    public static final FitCheck NONE = new FitCheck(List.of());
    /** A bone end within this distance (picture pixels) of where the fit put it has not been moved. */
    static final double UNMOVED = 0.01;

    private final List<UnsureJoint> marks;

    private FitCheck(List<UnsureJoint> marks) {
        this.marks = List.copyOf(marks);
    }

    /** The joints to check that a saved project named ({@link #remaining}). */
    public static FitCheck of(List<UnsureJoint> marks) {
        return marks.isEmpty() ? NONE : new FitCheck(marks);
    }

    /** The joints of {@code fit} it is unsure of. */
    public static FitCheck of(FitResult fit) {
        double[] j = Biped.joints(fit.rig());
        List<UnsureJoint> marks = new ArrayList<>();
        for (int i = 0; i < Biped.JOINT_COUNT; i++) {
            if (fit.confidence(i) < FitResult.UNSURE) {
                String bone = i == 0 ? Biped.BONES.get(0) : Biped.BONES.get(i - 1);
                marks.add(new UnsureJoint(bone, i == 0, j[2 * i], j[2 * i + 1]));
            }
        }
        return marks.isEmpty() ? NONE : new FitCheck(marks);
    }

    public boolean isEmpty() {
        return marks.isEmpty();
    }

    /** What the marked joints still where the fit put them in {@code rig} are called ("left knee", ...). */
    public List<String> toCheck(SkeletonData rig) {
        List<String> r = new ArrayList<>();
        for (UnsureJoint m : remaining(rig)) {
            r.add(m.label());
        }
        return r;
    }

    /** The marked joints still where the fit put them in {@code rig} (what a saved project keeps). */
    public List<UnsureJoint> remaining(SkeletonData rig) {
        List<UnsureJoint> r = new ArrayList<>();
        for (UnsureJoint m : marks) {
            if (unmoved(m, rig)) {
                r.add(m);
            }
        }
        return r;
    }

    /**
     * Marks the control points to check: {@code out[j]} becomes true for joint {@code j} of
     * {@code joints} (the joints of {@code rig}) when it is a marked joint the user has not moved.
     * Does not allocate.
     */
    void mark(SkeletonData rig, Joints joints, boolean[] out) {
        java.util.Arrays.fill(out, false);
        for (UnsureJoint m : marks) {
            int b = rig.indexOf(m.bone());
            if (b >= 0 && unmoved(m, rig)) {
                out[joints.jointOf(b, !m.start())] = true;
            }
        }
    }

    private static boolean unmoved(UnsureJoint m, SkeletonData rig) {
        int b = rig.indexOf(m.bone());
        if (b < 0) {
            return false;
        }
        var d = rig.bone(b);
        double x = m.start() ? d.startX() : d.endX(), y = m.start() ? d.startY() : d.endY();
        return Math.abs(x - m.x()) <= UNMOVED && Math.abs(y - m.y()) <= UNMOVED;
    }

    /** A notice for the user naming the joints to check, or null when there are none. */
    public String notice(SkeletonData rig) {
        List<String> c = toCheck(rig);
        return c.isEmpty() ? null : "Check the " + String.join(", ", c) + ": the fit is unsure of "
                + (c.size() == 1 ? "it (drawn red)" : "them (drawn red)");
    }
}
