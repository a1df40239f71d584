package org.posegen.skeleton.fit;

/**
 * A medial path as a polyline in cell coordinates (cell centres at i + 0.5), lightly smoothed,
 * with each point's distance to the outline (the limb's half width there) and its arc length.
 */
final class Trace {
    final int[] cells;
    final double[] x, y, r, s;

    Trace(int[] cells, WorkMask m, float[] inside) {
        this.cells = cells;
        int n = cells.length;
        double[] rx = new double[n], ry = new double[n];
        r = new double[n];
        for (int i = 0; i < n; i++) {
            rx[i] = cells[i] % m.w + 0.5;
            ry[i] = cells[i] / m.w + 0.5;
            r[i] = inside[cells[i]];
        }
        x = smooth(rx, 2);
        y = smooth(ry, 2);
        s = new double[n];
        for (int i = 1; i < n; i++) {
            s[i] = s[i - 1] + Math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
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
     * The arc length of a corner near index {@code ic}: straight lines fitted to the path before
     * ({@code i0} to a little before {@code ic}) and after it (a little after {@code ic} to
     * {@code i1}) meet at the corner: its position and the arc length of its nearest path point
     * ({x, y, arc}); on too short a side or nearly parallel lines, null. The lines use many cells, so the corner moves
     * smoothly with the outline instead of from path cell to path cell.
     */
    double[] corner(int i0, int ic, int i1) {
        int gap = 3;
        double[] a = line(i0, ic - gap), b = line(ic + gap, i1);
        if (a == null || b == null) {
            return null;
        }
        double cross = a[2] * b[3] - a[3] * b[2];
        if (Math.abs(cross) < Math.sin(Math.toRadians(15))) {
            return null;
        }
        double t = ((b[0] - a[0]) * b[3] - (b[1] - a[1]) * b[2]) / cross;
        double px = a[0] + t * a[2], py = a[1] + t * a[3];
        double bestD = Double.MAX_VALUE, arc = s[ic];
        for (int i = Math.max(0, i0); i < Math.min(s.length - 1, i1); i++) {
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

    /** A line fitted to the points i0..i1 (their centre and principal direction), or null for fewer than 3 points. */
    private double[] line(int i0, int i1) {
        i0 = Math.max(0, i0);
        i1 = Math.min(s.length - 1, i1);
        int n = i1 - i0 + 1;
        if (n < 3) {
            return null;
        }
        double cx = 0, cy = 0;
        for (int i = i0; i <= i1; i++) {
            cx += x[i];
            cy += y[i];
        }
        cx /= n;
        cy /= n;
        double sxx = 0, sxy = 0, syy = 0;
        for (int i = i0; i <= i1; i++) {
            double dx = x[i] - cx, dy = y[i] - cy;
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
        }
        double angle = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        return new double[]{cx, cy, Math.cos(angle), Math.sin(angle)};
    }
}
