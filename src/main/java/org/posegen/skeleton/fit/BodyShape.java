package org.posegen.skeleton.fit;

/**
 * What the silhouette shows of the body along medial paths ({@link Trace}), in cell coordinates of
 * one {@link WorkMask}: the torso, the top of a shoulder, the top of the gap between the legs, a
 * neck below the head, whether a limb ends at a cut that opened a loop. Static methods.
 */
final class BodyShape {
    private BodyShape() {
    }

    /** The top of the gap between the legs (the first row, going down, with background between the two leg paths), or NaN. */
    static double crotch(WorkMask m, Trace a, Trace b) {
        int top = (int) Math.floor(Math.min(a.y[0], b.y[0]));
        int bottom = (int) Math.floor(Math.min(a.y[a.size() - 1], b.y[b.size() - 1]));
        for (int y = Math.max(0, top); y <= bottom && y < m.h; y++) {
            double[] pa = pointAtHeight(a, y + 0.5), pb = pointAtHeight(b, y + 0.5);
            if (pa == null || pb == null) {
                continue;
            }
            int x0 = (int) Math.floor(Math.min(pa[0], pb[0])) + 1, x1 = (int) Math.floor(Math.max(pa[0], pb[0])) - 1;
            for (int x = Math.max(0, x0); x <= x1 && x < m.w; x++) {
                if (!m.in[y * m.w + x]) {
                    return y;
                }
            }
        }
        return Double.NaN;
    }

    /** The first point of the trace at height {@code y} (the trace going down), or null. */
    static double[] pointAtHeight(Trace t, double y) {
        for (int i = 1; i < t.size(); i++) {
            if ((t.y[i - 1] - y) * (t.y[i] - y) <= 0 && t.y[i] != t.y[i - 1]) {
                double f = (y - t.y[i - 1]) / (t.y[i] - t.y[i - 1]);
                return new double[]{t.x[i - 1] + f * (t.x[i] - t.x[i - 1]), y};
            }
        }
        return null;
    }

    /** The middle of the gap between the legs' paths on the crotch's row. */
    static double gapMiddle(WorkMask m, Trace a, Trace b, double crotch) {
        double[] pa = pointAtHeight(a, crotch + 0.5), pb = pointAtHeight(b, crotch + 0.5);
        return pa == null || pb == null ? m.w / 2.0 : (pa[0] + pb[0]) / 2;
    }

    /**
     * A narrowing of the spine path in its upper 45 % of the height: a point at most 0.75 of the widest
     * point above it (the head) and 0.6 of the widest below it (the body). The head is not looked for
     * in a fixed top quarter: on a figure of realistic proportions (a head an eighth of the height)
     * that reaches into the chest, and the neck above it was missed.
     */
    static boolean showsNeck(Trace t, double height) {
        int n = 0;
        while (n < t.size() && t.s[n] <= 0.45 * height) {
            n++;
        }
        double[] after = new double[t.size() + 1]; // the widest point from i on
        for (int i = t.size() - 1; i >= 0; i--) {
            after[i] = Math.max(after[i + 1], t.r[i]);
        }
        double head = 0;
        for (int i = 0; i < n; i++) {
            head = Math.max(head, t.r[i]);
            if (t.r[i] <= 0.75 * head && t.r[i] <= 0.6 * after[i]) {
                return true;
            }
        }
        return false;
    }

    /** True when the trace ends within four cells of a cut that opened a loop (an arm whose hand is on the hip). */
    static boolean nearLoopCut(WorkMask m, Trace t, boolean[] loops) {
        int end = t.cells[t.size() - 1], ex = end % m.w, ey = end / m.w;
        for (int y = Math.max(0, ey - 4); y <= Math.min(m.h - 1, ey + 4); y++) {
            for (int x = Math.max(0, ex - 4); x <= Math.min(m.w - 1, ex + 4); x++) {
                if (loops[y * m.w + x]) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * The point {@code ratio} of the way along an arm from its shoulder to arc {@code s1} of its
     * trace: along the trace from arc {@code s0}, where it leaves the torso, but from the shoulder
     * itself when that sits well above (6 % of the height, blended over 2 % either side: an arm
     * hanging along the body leaves it low, at the armpit or further down). The point, and the
     * weight (0..1) of the line from the shoulder in it.
     */
    static double[] fromShoulder(double[] shoulder, Trace t, double s0, double s1, double ratio, double height) {
        double[] p0 = t.pointAt(s0), along = t.pointAt(s0 + ratio * (s1 - s0)), from = alongFrom(shoulder, t, s0, s1, ratio);
        double w = Placement.evidence(Math.hypot(p0[0] - shoulder[0], p0[1] - shoulder[1]), 0.06 * height, 0.02 * height);
        return new double[]{w * from[0] + (1 - w) * along[0], w * from[1] + (1 - w) * along[1], w};
    }

    /**
     * The point {@code ratio} of the way along the line from {@code joint} to the trace's point at arc
     * {@code s0} and on along the trace to arc {@code s1} (a limb from its root joint, which may sit
     * away from where the limb's path leaves the torso: a shoulder above an armpit low on the body).
     */
    static double[] alongFrom(double[] joint, Trace t, double s0, double s1, double ratio) {
        double[] p0 = t.pointAt(s0);
        double d = Math.hypot(p0[0] - joint[0], p0[1] - joint[1]), want = ratio * (d + s1 - s0);
        if (want >= d) {
            return t.pointAt(s0 + want - d);
        }
        return new double[]{joint[0] + (p0[0] - joint[0]) * want / d, joint[1] + (p0[1] - joint[1]) * want / d};
    }

    /** The middle of the run of opaque cells of the row through {@code p} that holds it (its x when outside). */
    static double runMiddle(WorkMask m, double[] p) {
        int x = (int) Math.floor(p[0]), y = (int) Math.floor(p[1]);
        if (x < 0 || y < 0 || x >= m.w || y >= m.h || !m.in[y * m.w + x]) {
            return p[0];
        }
        int a = x, b = x;
        while (a > 0 && m.in[y * m.w + a - 1]) {
            a--;
        }
        while (b < m.w - 1 && m.in[y * m.w + b + 1]) {
            b++;
        }
        return (a + b + 1) / 2.0;
    }

    /**
     * A shoulder sits one arm half width below the top of the shoulder: where the outline above it
     * is nearer than that (an arm hanging down leaves the torso low, at the armpit), it is moved up.
     * The top is the first outline met going straight up from the shoulder (so a head above a gap
     * does not count), between cells.
     */
    static double[] underShoulderTop(WorkMask m, double[] p, double r) {
        double up = CentreLine.edge(m, p, 0, -1, p[1]);
        if (Double.isNaN(up)) {
            return p;
        }
        double want = p[1] - up + r;
        return want < p[1] ? new double[]{p[0], want} : p;
    }

    /** The torso: the silhouette opened by a disc of radius {@code rOpen}, the part holding cell {@code seed}. */
    static boolean[] torso(WorkMask m, float[] inside, double rOpen, int seed) {
        int n = m.in.length;
        boolean[] core = new boolean[n];
        for (int i = 0; i < n; i++) {
            core[i] = inside[i] >= rOpen;
        }
        float[] d = DistanceTransform.toNearest(core, m.w, m.h);
        boolean[] opened = new boolean[n];
        for (int i = 0; i < n; i++) {
            opened[i] = m.in[i] && d[i] <= rOpen;
        }
        Components c = Components.of(opened, m.w, m.h);
        int id = c.label[seed];
        boolean[] t = new boolean[n];
        for (int i = 0; i < n; i++) {
            t[i] = id != 0 && c.label[i] == id;
        }
        return t;
    }
}
