package org.posegen.skeleton.fit;

/**
 * Where a limb's medial path leaves the torso, between cells. The torso is the silhouette opened
 * by a disc of radius R ({@link BodyShape#torso}): the union of the discs of radius R whose centres
 * lie at least R from the outline (the core), so a point is in it while its distance to the core is
 * at most R. Measured on whole cells, the core's edge steps by a cell as the outline moves by part
 * of one, and the exit with it. Here the core's edge is placed between cells: a core cell c near
 * its edge, whose distance to the outline between cells ({@link Trace#nearestOutline}) is D(c),
 * has the edge about D(c) - R beyond it, so a point's distance to the core is taken as the least
 * |p - c| - (D(c) - R) over the cells of a band just inside the edge, which moves smoothly with the
 * outline. The exit is where that distance crosses R along the path, interpolated between path
 * points, nearest the whole-cell exit. R itself should then be measured between cells too. Cell
 * coordinates of one {@link WorkMask}; allocates only its scratch.
 */
final class TorsoExit {
    /** The band: core cells whose own distance to the outside is at most this much over R. */
    private static final double BAND = 1.5;
    /** Path points this many either side of the whole-cell exit are searched for the crossing. */
    private static final int WINDOW = 6;

    private TorsoExit() {
    }

    /**
     * The arc length along {@code t} where it leaves {@code torso} (opened by radius {@code rOpen})
     * between cells, near path index {@code last}, the last point whose cell is in the torso; that
     * point's arc when no crossing is found near it.
     */
    static double arc(WorkMask m, float[] inside, boolean[] torso, double rOpen, Trace t, int last) {
        int k0 = Math.max(0, last - WINDOW), k1 = Math.min(t.size() - 1, last + WINDOW);
        double reach = rOpen + BAND + 2;
        int x0 = m.w, y0 = m.h, x1 = -1, y1 = -1;
        for (int k = k0; k <= k1; k++) {
            x0 = Math.min(x0, (int) Math.floor(t.x[k] - reach));
            y0 = Math.min(y0, (int) Math.floor(t.y[k] - reach));
            x1 = Math.max(x1, (int) Math.ceil(t.x[k] + reach));
            y1 = Math.max(y1, (int) Math.ceil(t.y[k] + reach));
        }
        java.util.List<double[]> band = new java.util.ArrayList<>(); // x, y, D - R
        for (int y = Math.max(0, y0); y <= Math.min(m.h - 1, y1); y++) {
            for (int x = Math.max(0, x0); x <= Math.min(m.w - 1, x1); x++) {
                int c = y * m.w + x;
                if (torso[c] && inside[c] >= rOpen && inside[c] <= rOpen + BAND) {
                    double[] p = {x + 0.5, y + 0.5};
                    band.add(new double[]{p[0], p[1], Trace.nearestOutline(m, p, inside[c] + 1, inside[c]) - rOpen});
                }
            }
        }
        if (band.isEmpty()) {
            return t.s[last];
        }
        double[] f = new double[k1 - k0 + 1]; // each point's distance to the core, less R
        for (int k = k0; k <= k1; k++) {
            double best = Double.POSITIVE_INFINITY;
            for (double[] c : band) {
                best = Math.min(best, Math.hypot(t.x[k] - c[0], t.y[k] - c[1]) - c[2]);
            }
            f[k - k0] = best - rOpen;
        }
        double found = Double.NaN, off = Double.POSITIVE_INFINITY;
        for (int k = k0; k < k1; k++) {
            double a = f[k - k0], b = f[k + 1 - k0];
            if (a <= 0 && b > 0) {
                double s = t.s[k] + (t.s[k + 1] - t.s[k]) * -a / (b - a);
                if (Math.abs(s - t.s[last]) <= off) {
                    off = Math.abs(s - t.s[last]);
                    found = s;
                }
            }
        }
        return Double.isNaN(found) ? t.s[last] : found;
    }
}
