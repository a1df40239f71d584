package org.posegen.math;

/**
 * Bone angles as the thesis defines them (5.5), seen on screen: the angle at a bone's start between
 * the +X axis and the vector start to end, counter-clockwise on screen, so 0 = right, pi/2 = up,
 * pi = left, 3pi/2 = down. Positions are picture pixels with y pointing down, which is why the
 * y difference enters with a minus sign. Angles are radians unless a name says degrees.
 */
public final class Angles {
    public static final double TWO_PI = 2 * Math.PI;

    private Angles() {
    }

    /**
     * The screen angle of the vector from (sx, sy) to (ex, ey) in [0, 2pi). Computed like the
     * thesis, from the arccos of the normalised dot product with +X (0..pi); the end lying below the
     * start on screen selects the lower half (2pi - that angle).
     *
     * @throws IllegalArgumentException for a zero-length vector, which has no angle
     */
    public static double boneAngle(double sx, double sy, double ex, double ey) {
        double dx = ex - sx, dy = sy - ey; // dy: up on screen is positive
        double len = Math.hypot(dx, dy);
        if (len == 0) {
            throw new IllegalArgumentException("a zero-length bone has no angle");
        }
        double a = Math.acos(Math.max(-1, Math.min(1, dx / len)));
        if (dy < 0) {
            a = TWO_PI - a;
        }
        return a >= TWO_PI ? a - TWO_PI : a;
    }

    /** Maps any angle into [0, 2pi). */
    public static double normalize(double a) {
        double r = a % TWO_PI;
        if (r < 0) {
            r += TWO_PI;
        }
        return r >= TWO_PI ? 0 : r;
    }

    /**
     * The shortest signed rotation that turns angle {@code from} into angle {@code to}, in (-pi, pi];
     * positive is counter-clockwise on screen.
     */
    public static double shortestRotation(double from, double to) {
        double d = normalize(to - from);
        return d > Math.PI ? d - TWO_PI : d;
    }
}
