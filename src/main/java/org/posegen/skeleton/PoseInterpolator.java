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
            delta[b] = Angles.shortestRotation(from[b], to[b]);
        }
    }

    /** Absolute angles (radians) at {@code t} in [0, 1]: 0 is the start pose, 1 the target pose. */
    public double[] anglesAt(double t) {
        double[] a = new double[from.length];
        for (int b = 0; b < a.length; b++) {
            a[b] = Angles.normalize(from[b] + t * delta[b]);
        }
        return a;
    }

    /** Parameter of frame {@code k} (1-based) of {@code n}: frame 1 is the start, frame n the target. */
    public static double frameParameter(int k, int n) {
        return n <= 1 ? 1.0 : (double) (k - 1) / (n - 1);
    }
}
