package org.posegen.skeleton.fit;

/**
 * Moves a limb joint across its limb onto the limb's centre line: the middle of the chord through
 * the joint perpendicular to the limb, whose ends are where the cells' opaque fraction, bilinearly
 * interpolated, crosses one half (so the middle is found to a fraction of a cell, and moves
 * smoothly with the outline). Cell coordinates of one {@link WorkMask}; not thread-safe only in
 * that the mask must not change meanwhile.
 */
final class CentreLine {
    private static final double STEP = 0.125;
    /** The part of the chord's limit over which the move onto the centre line fades out. */
    private static final double FADE = 0.25;

    private CentreLine() {
    }

    /**
     * The point on the centre line nearest {@code p} across the limb running along (dx, dy), or
     * {@code p} itself when either chord end is farther than {@code maxHalf} cells (the chord then
     * leaves the limb: into the body, a hand or a foot). Between, the move fades out over the last
     * quarter of {@code maxHalf}, so a chord end crossing that limit moves the point a little, not
     * by a jump.
     */
    static double[] snap(WorkMask m, double[] p, double dx, double dy, double maxHalf) {
        double len = Math.hypot(dx, dy);
        if (len < 1e-9 || coverage(m, p[0], p[1]) < 0.5) {
            return p;
        }
        double nx = -dy / len, ny = dx / len;
        double a = edge(m, p, nx, ny, maxHalf), b = edge(m, p, -nx, -ny, maxHalf);
        if (Double.isNaN(a) || Double.isNaN(b)) {
            return p;
        }
        double t = Placement.clamp((maxHalf - Math.max(a, b)) / (FADE * maxHalf));
        double shift = t * t * (3 - 2 * t) * (a - b) / 2;
        return new double[]{p[0] + shift * nx, p[1] + shift * ny};
    }

    /** The distance from {@code p} along (ux, uy) to where the coverage falls below one half, or NaN beyond {@code max}. */
    static double edge(WorkMask m, double[] p, double ux, double uy, double max) {
        double prev = coverage(m, p[0], p[1]);
        for (double t = STEP; t <= max; t += STEP) {
            double c = coverage(m, p[0] + t * ux, p[1] + t * uy);
            if (c < 0.5) {
                return t - STEP + STEP * (prev - 0.5) / (prev - c);
            }
            prev = c;
        }
        return Double.NaN;
    }

    /** The opaque fraction at a point, interpolated between cell centres (0 outside the grid). */
    static double coverage(WorkMask m, double x, double y) {
        double fx = x - 0.5, fy = y - 0.5;
        int x0 = (int) Math.floor(fx), y0 = (int) Math.floor(fy);
        double tx = fx - x0, ty = fy - y0;
        return (1 - ty) * ((1 - tx) * cell(m, x0, y0) + tx * cell(m, x0 + 1, y0))
                + ty * ((1 - tx) * cell(m, x0, y0 + 1) + tx * cell(m, x0 + 1, y0 + 1));
    }

    private static double cell(WorkMask m, int x, int y) {
        return x < 0 || y < 0 || x >= m.w || y >= m.h ? 0 : m.coverage[y * m.w + x];
    }
}
