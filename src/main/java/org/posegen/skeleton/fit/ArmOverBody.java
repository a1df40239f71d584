package org.posegen.skeleton.fit;

/**
 * A forearm drawn over the body, found from the drawing's lines where the alpha shows none: from a
 * point of the arm's upper part (an arm along the body, cut free there), a straight strip turning
 * in towards the body whose two sides are drawn lines about an arm's width apart, each followed
 * along the strip, with no line along or across its middle, for at least a good part of a
 * forearm's length. The strip's start is the elbow. Past the line across its end (the cuff), the
 * hand is the region the lines close there ({@link HandRegion}), giving the wrist and the tip;
 * without one, the wrist is past the cuff and the tip a hand's length on. A line inside a coat (a
 * pocket, a belt, the front's edge) is not taken for an arm: it has no second line running beside
 * it from the elbow. A picture with no drawn lines finds nothing. Cell coordinates of one
 * {@link WorkMask}; static.
 */
final class ArmOverBody {
    /** The shortest run of the two lines that counts as a forearm, as a fraction of the height. */
    static final double MIN_RUN = 0.07;
    /** Where the elbow is looked for below the shoulder, and the longest forearm, as fractions of the height. */
    static final double ELBOW_FROM = 0.09, ELBOW_TO = 0.24, LONGEST = 0.18;
    /** Ink fractions that are a line and that are clear of one. */
    static final double LINE = 0.35, CLEAR = 0.25;

    /** The elbow, wrist and hand tip (x, y each), and the run's length in cells. */
    record Found(double[] elbow, double[] wrist, double[] tip, double run) {
    }

    private ArmOverBody() {
    }

    /**
     * The forearm over the body of the arm along trace {@code t} (from arc {@code s0}, its root),
     * turning towards {@code inward} (+1 the picture's right), or null when the lines show none.
     */
    static Found find(WorkMask m, Ink ink, Trace t, double s0, double rArm, double height, int inward) {
        java.util.List<double[]> found = new java.util.ArrayList<>(); // x, y, ux, uy, run
        double best = MIN_RUN * height;
        for (double a = s0 + ELBOW_FROM * height; a <= s0 + ELBOW_TO * height && a <= t.length(); a += 0.5) {
            double[] e = t.pointAt(a);
            for (int deg = 30; deg <= 135; deg += 5) {
                double phi = Math.toRadians(deg);
                double[] u = {inward * Math.sin(phi), Math.cos(phi)};
                double run = run(m, ink, e, u, rArm, LONGEST * height, null);
                if (run >= best - 1) {
                    found.add(new double[]{e[0], e[1], u[0], u[1], run});
                    best = Math.max(best, run);
                }
            }
        }
        // the longest strip with those nearly as long beside it, pooled (so that the forearm does not
        // jump from one strip to the next as the outline changes by a fraction of a cell): the axis
        // through the middles between the lines, from the first third of each run to the last
        double[] longest = null;
        for (double[] f : found) {
            longest = longest == null || f[4] > longest[4] ? f : longest;
        }
        if (longest == null || best <= MIN_RUN * height) {
            return null;
        }
        double[] a = {0, 0}, b = {0, 0}, first = {0, 0}, last = {0, 0};
        double n = 0;
        for (double[] f : found) {
            if (f[4] >= best - 1 && Math.hypot(f[0] - longest[0], f[1] - longest[1]) <= rArm / 2
                    && f[2] * longest[2] + f[3] * longest[3] >= Math.cos(Math.toRadians(12))) {
                java.util.List<double[]> mids = new java.util.ArrayList<>();
                run(m, ink, new double[]{f[0], f[1]}, new double[]{f[2], f[3]}, rArm, LONGEST * height, mids);
                add(a, mean(mids, 0, mids.size() / 3));
                add(b, mean(mids, mids.size() - mids.size() / 3, mids.size()));
                add(first, mids.get(0));
                add(last, mids.get(mids.size() - 1));
                n++;
            }
        }
        double len = Math.hypot(b[0] - a[0], b[1] - a[1]);
        double[] u = len < 1e-9 ? new double[]{longest[2], longest[3]} : new double[]{(b[0] - a[0]) / len, (b[1] - a[1]) / len};
        for (double[] p : new double[][]{a, first, last}) {
            p[0] /= n;
            p[1] /= n;
        }
        double[] elbow = meets(t, a, u, s0 + ELBOW_FROM * height, s0 + ELBOW_TO * height + rArm), end = onAxis(a, u, last);
        elbow = elbow != null ? elbow : onAxis(a, u, first);
        double run = Math.hypot(end[0] - elbow[0], end[1] - elbow[1]);
        double[][] hand = hand(m, ink, elbow, u, run, rArm, height);
        if (hand != null) {
            return new Found(elbow, hand[0], hand[1], run);
        }
        double[] past = pastCuff(ink, elbow, u, run, rArm), wrist = past != null ? past
                : new double[]{elbow[0] + run * u[0], elbow[1] + run * u[1]}; // no hand drawn apart: along the forearm
        return new Found(elbow, wrist, tip(m, wrist, u, height), run);
    }

    /**
     * How far from {@code e} along {@code u} both sides of a strip about an arm wide are drawn
     * lines that run along it (each side's line is followed: its distance from the axis changes
     * little from step to step) and its middle is clear, inside the silhouette; gaps in the side lines
     * up to an arm half width are bridged, a line across the middle ends the strip. The middles
     * between the two lines go to {@code mids} when it is not null.
     */
    static double run(WorkMask m, Ink ink, double[] e, double[] u, double r, double longest, java.util.List<double[]> mids) {
        double nx = -u[1], ny = u[0], good = 0, miss = 0;
        double[] side = {Double.NaN, Double.NaN};
        for (double s = r; s <= longest; s += 0.5) {
            double x = e[0] + s * u[0], y = e[1] + s * u[1];
            boolean clear = ink.at(x, y) < CLEAR && ink.at(x + 0.3 * r * nx, y + 0.3 * r * ny) < CLEAR
                    && ink.at(x - 0.3 * r * nx, y - 0.3 * r * ny) < CLEAR;
            if (CentreLine.coverage(m, x, y) < 0.5 || !clear) {
                break; // a line across the strip ends it
            }
            double a = line(ink, x, y, nx, ny, r, side[0]), b = line(ink, x, y, -nx, -ny, r, side[1]);
            if (!Double.isNaN(a) && !Double.isNaN(b)) {
                side[0] = a;
                side[1] = b;
                good = s;
                if (mids != null) {
                    mids.add(new double[]{x + (a - b) / 2 * nx, y + (a - b) / 2 * ny});
                }
                miss = 0;
            } else if ((miss += 0.5) > r) {
                break;
            }
        }
        return good;
    }

    private static void add(double[] sum, double[] p) {
        sum[0] += p[0];
        sum[1] += p[1];
    }

    private static double[] mean(java.util.List<double[]> p, int from, int to) {
        double x = 0, y = 0;
        to = Math.max(to, from + 1);
        for (int i = from; i < to; i++) {
            x += p.get(i)[0];
            y += p.get(i)[1];
        }
        return new double[]{x / (to - from), y / (to - from)};
    }

    /** Where the line through {@code a} along {@code u} crosses the trace between arcs {@code from} and {@code to} (the elbow on the upper arm), or null. */
    private static double[] meets(Trace t, double[] a, double[] u, double from, double to) {
        double[] prev = null;
        double prevSide = 0;
        for (double s = from; s <= Math.min(to, t.length()); s += 0.5) {
            double[] p = t.pointAt(s);
            double side = (p[0] - a[0]) * -u[1] + (p[1] - a[1]) * u[0];
            if (prev != null && prevSide * side <= 0 && prevSide != side) {
                double f = prevSide / (prevSide - side);
                return new double[]{prev[0] + f * (p[0] - prev[0]), prev[1] + f * (p[1] - prev[1])};
            }
            prev = p;
            prevSide = side;
        }
        return null;
    }

    /** The foot of the perpendicular from {@code p} on the line through {@code a} along unit {@code u}. */
    private static double[] onAxis(double[] a, double[] u, double[] p) {
        double t = (p[0] - a[0]) * u[0] + (p[1] - a[1]) * u[1];
        return new double[]{a[0] + t * u[0], a[1] + t * u[1]};
    }

    /**
     * The distance from (x, y) along (nx, ny) to a line between 0.4 and 2 arm half widths, the one
     * nearest {@code was} (the same side's line a step before, when known) and within a third of an
     * arm half width of it; NaN when there is none.
     */
    private static double line(Ink ink, double x, double y, double nx, double ny, double r, double was) {
        double best = Double.NaN;
        for (double d = 0.4 * r; d <= 2 * r; d += 0.25) {
            if (ink.at(x + d * nx, y + d * ny) >= LINE) {
                if (Double.isNaN(was)) {
                    return d;
                }
                if (Math.abs(d - was) <= r / 3 + 0.5 && (Double.isNaN(best) || Math.abs(d - was) < Math.abs(best - was))) {
                    best = d;
                }
            }
        }
        return best;
    }

    /**
     * The hand drawn beyond the cuff ({@link HandRegion}): the closed region found past the line
     * across the strip's end, from points across the strip's width; the one reaching farthest from
     * the elbow. Its wrist and tip, or null.
     */
    private static double[][] hand(WorkMask m, Ink ink, double[] elbow, double[] u, double run, double r, double height) {
        double nx = -u[1], ny = u[0], far = -1;
        double[][] best = null;
        for (int k = -4; k <= 4; k++) {
            double o = k * r / 4;
            double[] from = {elbow[0] + o * nx, elbow[1] + o * ny};
            double[] seed = pastCuff(ink, from, u, run, r);
            double[][] h = seed == null ? null : HandRegion.at(m, ink, seed, elbow, height);
            if (h != null) {
                double d = Math.hypot(h[1][0] - elbow[0], h[1][1] - elbow[1]);
                if (d > far) {
                    far = d;
                    best = h;
                }
            }
        }
        return best;
    }

    /** The first point past the line met along {@code u} from {@code run} on (within 1.5 arm half widths), or null. */
    private static double[] pastCuff(Ink ink, double[] e, double[] u, double run, double r) {
        double s = run;
        while (s < run + 1.5 * r && ink.at(e[0] + s * u[0], e[1] + s * u[1]) < LINE) {
            s += 0.25;
        }
        double cuff = s;
        while (s < cuff + r && ink.at(e[0] + s * u[0], e[1] + s * u[1]) >= LINE) {
            s += 0.25;
        }
        return cuff >= run + 1.5 * r || s >= cuff + r ? null : new double[]{e[0] + (s + 0.5) * u[0], e[1] + (s + 0.5) * u[1]};
    }

    /** A hand's length (7 % of the height) on from the wrist along {@code u}, or as far as the silhouette goes. */
    private static double[] tip(WorkMask m, double[] wrist, double[] u, double height) {
        double reach = 0;
        for (double s = 0.25; s <= 0.07 * height && CentreLine.coverage(m, wrist[0] + s * u[0], wrist[1] + s * u[1]) >= 0.5; s += 0.25) {
            reach = s;
        }
        return new double[]{wrist[0] + reach * u[0], wrist[1] + reach * u[1]};
    }
}
