package org.posegen.skeleton.fit;

/**
 * A medial path as a polyline in cell coordinates (cell centres at i + 0.5), lightly smoothed and
 * moved onto the limb's centre line between cells, with each point's distance to the outline (the
 * limb's half width there) and its arc length. The path's cells come from the working grid, but its
 * points follow the cells' coverage, so a picture drawn at another size, whose mask differs by a
 * cell here and there, gives nearly the same points.
 */
final class Trace {
    final int[] cells;
    final double[] x, y, r, s;
    /** How surely each point lies on a limb's centre line, 0..1: 1 where its chord across the path is a limb's, 0 at a junction. */
    final double[] onLine;
    private final WorkMask m;
    /** {@link #width(int)}, measured when first asked for (NaN until then). */
    private final double[] widths;

    Trace(int[] cells, WorkMask m, float[] inside) {
        this.cells = cells;
        this.m = m;
        int n = cells.length;
        double[] rx = new double[n], ry = new double[n];
        r = new double[n];
        onLine = new double[n];
        for (int i = 0; i < n; i++) {
            rx[i] = cells[i] % m.w + 0.5;
            ry[i] = cells[i] / m.w + 0.5;
            r[i] = inside[cells[i]];
        }
        x = smooth(rx, 2);
        y = smooth(ry, 2);
        onCentreLine(m);
        s = new double[n];
        for (int i = 1; i < n; i++) {
            s[i] = s[i - 1] + Math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
        }
        widths = new double[n];
        java.util.Arrays.fill(widths, Double.NaN);
    }

    /**
     * The half width at point {@code i} between cells: its distance to the outline, the nearest
     * crossing of many rays, counted as {@link #r} counts (half a cell beyond the outline). Unlike
     * {@link #r}, which steps by whole cells as the outline moves, it moves smoothly with the
     * outline, so it is what places joints; the decisions about the body's shape compare {@link #r}.
     */
    double width(int i) {
        if (Double.isNaN(widths[i])) {
            double[] p = {x[i], y[i]};
            widths[i] = CentreLine.coverage(m, p[0], p[1]) < 0.5 ? r[i] : nearestOutline(m, p, r[i] + 2, r[i]);
        }
        return widths[i];
    }

    /**
     * Moves each point across the path onto the limb's centre line: the middle of its chord across
     * the path, between cells ({@link CentreLine}), so the points move smoothly with the outline
     * instead of from cell to cell. Where the chord is wider than the point's distance to the
     * outline (also between cells, the nearest of many directions) by more than the cells'
     * rounding (across a body that is taller than wide, at a junction, a hand or the bend of a foot)
     * the path's own cell is kept, blended over a band ({@link #onLine}). The half widths stay the
     * cells' own distances, which the decisions about the body's shape compare.
     */
    private void onCentreLine(WorkMask m) {
        int n = x.length;
        double[] cx = x.clone(), cy = y.clone();
        for (int i = 0; i < n; i++) {
            int a = Math.max(0, i - 3), b = Math.min(n - 1, i + 3);
            double dx = cx[b] - cx[a], dy = cy[b] - cy[a], len = Math.hypot(dx, dy);
            if (len < 1e-9) {
                continue;
            }
            double nx = -dy / len, ny = dx / len, rE = r[i], max = 2 * rE + 2;
            double[] p = {cx[i], cy[i]};
            if (CentreLine.coverage(m, p[0], p[1]) < 0.5) {
                continue;
            }
            double e1 = CentreLine.edge(m, p, nx, ny, max), e2 = CentreLine.edge(m, p, -nx, -ny, max);
            double rC = Double.isNaN(e1) || Double.isNaN(e2) ? Double.POSITIVE_INFINITY : (e1 + e2) / 2 + 0.5;
            double rD = rC - rE <= 1 ? rE : nearestOutline(m, p, rE + 1, rE); // off a limb, compared with the distance between cells
            double t = Placement.clamp((2 + 0.1 * rD - (rC - rD)) / (1 + 0.1 * rD)); // 1 up to a cell wider, 0 from 2 cells and a tenth wider
            double wt = t * t * (3 - 2 * t), shift = wt == 0 ? 0 : wt * (e1 - e2) / 2;
            x[i] = cx[i] + shift * nx;
            y[i] = cy[i] + shift * ny;
            onLine[i] = wt;
        }
    }

    /**
     * The distance from {@code p} to the outline, between cells: the nearest of the crossings in
     * 32 directions, counted as the distance transform counts (half a cell beyond the outline);
     * {@code fallback} when no direction reaches the outline within {@code max} (the cell's own
     * distance bounds it, so that is all that needs searching).
     */
    static double nearestOutline(WorkMask m, double[] p, double max, double fallback) {
        double best = Double.POSITIVE_INFINITY;
        for (int k = 0; k < RAYS; k++) {
            double e = CentreLine.edge(m, p, COS[k], SIN[k], Math.min(max, best));
            if (!Double.isNaN(e)) {
                best = Math.min(best, e);
            }
        }
        return best == Double.POSITIVE_INFINITY ? fallback : best + 0.5;
    }

    private static final int RAYS = 32;
    private static final double[] COS = new double[RAYS], SIN = new double[RAYS];

    static {
        for (int k = 0; k < RAYS; k++) {
            COS[k] = Math.cos(2 * Math.PI * k / RAYS);
            SIN[k] = Math.sin(2 * Math.PI * k / RAYS);
        }
    }

    private static double[] smooth(double[] v, int half) {
        int n = v.length;
        double[] o = new double[n];
        for (int i = 0; i < n; i++) {
            int k = Math.min(half, Math.min(i, n - 1 - i)); // symmetric window, shrinking at the ends
            double sum = 0;
            for (int j = i - k; j <= i + k; j++) {
                sum += v[j];
            }
            o[i] = sum / (2 * k + 1);
        }
        return o;
    }

    int size() {
        return cells.length;
    }

    double length() {
        return s[s.length - 1];
    }

    /** The last index whose arc length is at most {@code arc} (clamped to the path). */
    int indexAt(double arc) {
        int lo = 0, hi = s.length - 1;
        if (arc <= 0) {
            return 0;
        }
        if (arc >= s[hi]) {
            return hi;
        }
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (s[mid] <= arc) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }

    /** The point at arc length {@code arc}, interpolated, clamped to the path. */
    double[] pointAt(double arc) {
        int i = indexAt(arc);
        if (i >= s.length - 1) {
            return new double[]{x[i], y[i]};
        }
        double seg = s[i + 1] - s[i];
        double t = seg <= 0 ? 0 : Math.max(0, Math.min(1, (arc - s[i]) / seg));
        return new double[]{x[i] + t * (x[i + 1] - x[i]), y[i] + t * (y[i + 1] - y[i])};
    }

    /** The median half width over the arc range [a, b]. */
    double medianWidth(double a, double b) {
        int i0 = indexAt(a), i1 = Math.max(i0, indexAt(b));
        double[] v = java.util.Arrays.copyOfRange(r, i0, i1 + 1);
        java.util.Arrays.sort(v);
        return v[v.length / 2];
    }

    /** The median of {@link #width(int)} over the arc range [a, b]: a limb's half width between cells. */
    double medianSubWidth(double a, double b) {
        int i0 = indexAt(a), i1 = Math.max(i0, indexAt(b));
        double[] v = new double[i1 - i0 + 1];
        for (int i = i0; i <= i1; i++) {
            v[i - i0] = width(i);
        }
        java.util.Arrays.sort(v);
        return v[v.length / 2];
    }

    /** A trace of the cells from index {@code from} (inclusive) to the end. */
    Trace tail(int from, WorkMask m, float[] inside) {
        return new Trace(java.util.Arrays.copyOfRange(cells, from, cells.length), m, inside);
    }

    /**
     * The index in [from, to] (within [i0, i1]) farthest from the chord between the points at i0
     * and i1, that distance, and the arc length of the farthest point refined between path cells
     * (the vertex of the parabola through the largest distance and its neighbours), so that the
     * point moves smoothly as the outline moves by part of a cell.
     */
    double[] farthestFromChord(int i0, int i1, int from, int to) {
        double ax = x[i0], ay = y[i0], bx = x[i1], by = y[i1];
        double len = Math.max(1e-9, Math.hypot(bx - ax, by - ay));
        double best = -1;
        int bi = from;
        int lo = Math.max(from, i0), hi = Math.min(to, i1);
        for (int i = lo; i <= hi; i++) {
            double d = chordDistance(i, ax, ay, bx, by, len);
            if (d > best) {
                best = d;
                bi = i;
            }
        }
        double arc = s[bi];
        if (bi > lo && bi < hi) {
            double dm = chordDistance(bi - 1, ax, ay, bx, by, len), dp = chordDistance(bi + 1, ax, ay, bx, by, len);
            double curve = dm - 2 * best + dp;
            if (curve < 0) {
                double off = Math.max(-0.5, Math.min(0.5, 0.5 * (dm - dp) / curve));
                arc = off < 0 ? s[bi] + off * (s[bi] - s[bi - 1]) : s[bi] + off * (s[bi + 1] - s[bi]);
            }
        }
        return new double[]{bi, best, arc};
    }

    private double chordDistance(int i, double ax, double ay, double bx, double by, double len) {
        return Math.abs((bx - ax) * (y[i] - ay) - (by - ay) * (x[i] - ax)) / len;
    }

    /**
     * A corner near arc length {@code centre}: straight lines fitted to the path before it (from
     * arc {@code from} to {@code gap} before the corner) and after it ({@code gap} after the corner
     * to arc {@code to}) meet at the corner: its position and the arc length of its nearest path
     * point ({x, y, arc}); on too short a side or nearly parallel lines, null. The points fade in
     * and out of each line over a cell of arc, and the lines use many cells, so the corner moves
     * smoothly with the outline instead of from path cell to path cell.
     */
    double[] corner(double from, double centre, double to, double gap) {
        double[] a = line(from, centre - gap), b = line(centre + gap, to);
        if (a == null || b == null) {
            return null;
        }
        double cross = a[2] * b[3] - a[3] * b[2];
        if (Math.abs(cross) < Math.sin(Math.toRadians(15))) {
            return null;
        }
        double t = ((b[0] - a[0]) * b[3] - (b[1] - a[1]) * b[2]) / cross;
        double px = a[0] + t * a[2], py = a[1] + t * a[3];
        double bestD = Double.MAX_VALUE, arc = centre;
        for (int i = Math.max(0, indexAt(from)); i < Math.min(s.length - 1, indexAt(to) + 1); i++) {
            double ex = x[i + 1] - x[i], ey = y[i + 1] - y[i], l2 = ex * ex + ey * ey;
            double u = l2 <= 0 ? 0 : Math.max(0, Math.min(1, ((px - x[i]) * ex + (py - y[i]) * ey) / l2));
            double d = Math.hypot(x[i] + u * ex - px, y[i] + u * ey - py);
            if (d < bestD) {
                bestD = d;
                arc = s[i] + u * (s[i + 1] - s[i]);
            }
        }
        return new double[]{px, py, arc};
    }

    /** The arc length of the path point nearest {@code p}. */
    double arcNearest(double[] p) {
        int best = 0;
        for (int i = 1; i < s.length; i++) {
            best = Math.hypot(x[i] - p[0], y[i] - p[1]) < Math.hypot(x[best] - p[0], y[best] - p[1]) ? i : best;
        }
        return s[best];
    }

    /**
     * A line fitted to the points with arc length between {@code lo} and {@code hi} (their
     * weighted centre and principal direction; each point fades in over a cell of arc at either
     * end, and counts as surely as it lies on a centre line), or null when the points weigh less than three.
     */
    double[] line(double lo, double hi) {
        double cx = 0, cy = 0, sum = 0;
        int i0 = indexAt(lo - 1), i1 = Math.min(s.length - 1, indexAt(hi + 1) + 1);
        double[] w = new double[i1 - i0 + 1];
        for (int i = i0; i <= i1; i++) {
            double wt = Placement.clamp(s[i] - lo + 0.5) * Placement.clamp(hi - s[i] + 0.5) * onLine[i];
            w[i - i0] = wt;
            cx += wt * x[i];
            cy += wt * y[i];
            sum += wt;
        }
        if (sum < 3) {
            return null;
        }
        cx /= sum;
        cy /= sum;
        double sxx = 0, sxy = 0, syy = 0;
        for (int i = i0; i <= i1; i++) {
            double dx = x[i] - cx, dy = y[i] - cy, wt = w[i - i0];
            sxx += wt * dx * dx;
            sxy += wt * dx * dy;
            syy += wt * dy * dy;
        }
        double angle = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        return new double[]{cx, cy, Math.cos(angle), Math.sin(angle)};
    }
}
