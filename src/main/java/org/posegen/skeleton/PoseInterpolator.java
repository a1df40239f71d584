package org.posegen.skeleton;

import org.posegen.math.Angles;

/**
 * In-between frames from one pose to another: every bone's absolute angle moves the shortest way,
 * evenly, from its start angle to its target angle.
 */
public final class PoseInterpolator {
    private final double[] from;
    private final double[] delta;

    /**
     * @param start  the skeleton in the start pose (read, not changed)
     * @param target the target angles in radians by bone index, NaN for bones the target does not
     *               list (they ride along with their parents)
     */
    public PoseInterpolator(Skeleton start, double[] target) {
        Skeleton probe = new Skeleton(start.data());
        probe.set(start);
        from = start.angles();
        probe.setAngles(target);
        double[] to = probe.angles();
        delta = new double[from.length];
        for (int b = 0; b < from.length; b++) {
            // bones the target does not list ride along with their parents all the way
            delta[b] = Double.isNaN(target[b]) ? Double.NaN : Angles.shortestRotation(from[b], to[b]);
        }
    }

    /**
     * Absolute angles (radians) at {@code t} in [0, 1], for {@link Skeleton#setAngles}: 0 is the start
     * pose, 1 the target pose; NaN for bones the target does not list, which keep their angle to their
     * parent throughout.
     */
    public double[] anglesAt(double t) {
        return anglesAt(t, new double[from.length]);
    }

    /** {@link #anglesAt(double)} into {@code out}, which is returned. */
    public double[] anglesAt(double t, double[] out) {
        for (int b = 0; b < out.length; b++) {
            out[b] = Double.isNaN(delta[b]) ? Double.NaN : Angles.normalize(from[b] + t * delta[b]);
        }
        return out;
    }

    /** Parameter of frame {@code k} (1-based) of {@code n}: frame 1 is the start, frame n the target. */
    public static double frameParameter(int k, int n) {
        return n <= 1 ? 1.0 : (double) (k - 1) / (n - 1);
    }
}
