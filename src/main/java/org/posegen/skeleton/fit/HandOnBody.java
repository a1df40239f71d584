package org.posegen.skeleton.fit;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;

/**
 * A hand drawn over the body at the end of an arm that rejoins the body (a hand on the hip, the
 * belly or the thigh), found from the drawing's colours and lines where the alpha shows none.
 * Past the line across the arm where it rejoins the body, the regions of one colour, bounded by
 * drawn lines, other colours or the outline, are filled on a grid of quarter cells within a disc a
 * little larger than a forearm and a hand; a region reaching the disc's rim is the body under the
 * hand. Going on from the arm along the forearm's line, the last closed region before the body is
 * the hand; closed regions of its colour that only a drawn line parts from it (its fingers, the
 * end of a forearm of the same colour) join it. Its wrist is where it starts, or, when it goes on
 * from the arm itself (a bare forearm and hand of one colour), where it widens beyond the
 * forearm's width; its tip is its point farthest from the wrist. A drawing with the hand in the
 * body's colour and no lines shows nothing (null). Cell coordinates of one {@link WorkMask}
 * (before any cut); static, allocating only its grid.
 */
final class HandOnBody {
    /** The grid's spacing, in cells. */
    static final double STEP = 0.25;
    /** The disc searched around where the arm rejoins the body, and the walk along the forearm's line, as fractions of the height. */
    static final double REACH = 0.16, WALK = 0.14;
    /** A hand covers at least a disc of this radius (a fraction of the height): smaller regions are buttons, nails, specks. */
    static final double SMALLEST = 0.012;
    /** Colours at most this far apart (RGB distance) are one colour. */
    static final int SAME = 60;
    /** A drawn line parting a finger from the hand is at most this thick, as a fraction of the height. */
    static final double BRIDGE = 0.012;
    /** The walks along the forearm's line fan out this many degrees either side (the hand may turn at the wrist). */
    static final int FAN = 24;
    /** The confidence of a wrist and tip the drawing shows. */
    static final double SHOWN = 0.6;

    private static final int UNSEEN = 0, BLOCKED = -1;

    private HandOnBody() {
    }

    /**
     * The wrist and the tip (x, y each) of the hand over the body past {@code entry}, the middle of
     * the arm's cross-section where it rejoins the body, along unit {@code u} (the forearm's
     * direction), for an arm of half width {@code r} whose forearm is {@code wF} cells wide there;
     * null when the drawing shows no hand there.
     */
    static double[][] find(WorkMask m, Ink ink, double[] elbow, double[] entry, double[] u, double r, double wF, double height) {
        Grid g = new Grid(m, ink, entry, u, height);
        double nx = -u[1], ny = u[0];
        List<Region> walked = new ArrayList<>();
        for (int deg = -FAN; deg <= FAN; deg += FAN / 3) {
            double a = Math.toRadians(deg), vx = u[0] * Math.cos(a) - u[1] * Math.sin(a), vy = u[0] * Math.sin(a) + u[1] * Math.cos(a);
            for (double o : new double[]{-0.5 * r, 0, 0.5 * r}) {
                Region last = walk(g, entry[0] + o * nx, entry[1] + o * ny, vx, vy, height);
                if (last != null && !walked.contains(last)) {
                    walked.add(last);
                }
            }
        }
        if (walked.isEmpty()) {
            return null;
        }
        Region far = walked.get(0);
        for (Region q : walked) {
            far = g.reach(q) > g.reach(far) ? q : far;
        }
        List<Region> hand = new ArrayList<>();
        for (Region q : walked) {
            if (distance(q.colour, far.colour) <= SAME) {
                hand.add(q);
            }
        }
        g.bridge(hand, far.colour, (int) Math.ceil(BRIDGE * height / STEP));
        return wristAndTip(g, hand, wF, elbow);
    }

    /**
     * The last closed region (of a hand's size at least) met going from (x, y) along (vx, vy) before
     * the walk goes on onto a region reaching the rim (the body past the hand), or null.
     */
    private static Region walk(Grid g, double x, double y, double vx, double vy, double height) {
        Region last = null;
        for (double s = 0; s <= WALK * height; s += STEP) {
            int c = g.index(x + s * vx, y + s * vy);
            Region q = c < 0 ? null : g.regionAt(c);
            if (q == null) {
                continue; // a line, or outside the silhouette
            }
            if (!q.closed && last != null) {
                break;
            }
            if (q.closed && g.large(q)) {
                last = q;
            }
        }
        return last;
    }

    /**
     * The wrist, the tip and the confidence ({w}, {t}, {c}) of the hand made of {@code hand}'s
     * regions, on a forearm {@code wF} cells wide from {@code elbow}; the tip is the point farthest
     * from the wrist. A hand that starts on its own (of another colour than the forearm, or drawn
     * apart from it) has its wrist in the middle of its part nearest the elbow. A hand going on
     * from the forearm in its colour has it where the regions touching the line across the arm
     * widen past the forearm's width or, when they do not, where a drawn line parts them from the
     * rest of the hand; a hand no wider than its forearm and not parted from it by a line is not
     * told from it (null).
     */
    private static double[][] wristAndTip(Grid g, List<Region> hand, double wF, double[] elbow) {
        List<double[]> pts = new ArrayList<>(), arm = new ArrayList<>(), rest = new ArrayList<>(); // s along, t across, x, y
        for (Region q : hand) {
            for (int c : q.points) {
                double[] p = g.point(c);
                pts.add(p);
                (q.touchesLine ? arm : rest).add(p);
            }
        }
        double[] u = g.u, w = null;
        if (!arm.isEmpty()) {
            double[] st = widening(arm, wF);
            st = st != null || rest.isEmpty() ? st : junction(arm, rest, BRIDGE * g.height + STEP);
            if (st != null) {
                w = new double[]{g.entry[0] + st[0] * u[0] - st[1] * u[1], g.entry[1] + st[0] * u[1] + st[1] * u[0]};
            } else {
                return null; // the forearm runs on into a hand no wider, or no hand is shown
            }
        } else { // the middle of the part nearest the elbow
            double near = Double.MAX_VALUE, far = -Double.MAX_VALUE;
            for (double[] p : pts) {
                double d = Math.hypot(p[2] - elbow[0], p[3] - elbow[1]);
                near = Math.min(near, d);
                far = Math.max(far, d);
            }
            w = middle(pts, elbow, near + Math.max(2 * STEP, 0.1 * (far - near)), false);
        }
        double[] t = farthest(pts, w), d = {t[0] - w[0], t[1] - w[1]};
        double len = Math.hypot(d[0], d[1]), in = Math.max(0, len - 0.5) / Math.max(1e-9, len);
        return new double[][]{w, {w[0] + in * d[0], w[1] + in * d[1]}, {SHOWN}}; // half a cell in: a round edge curves away
    }

    /**
     * The point of {@code pts} farthest from {@code from}: at the largest distance, in the mean
     * direction of the points within a cell of it, fading out (so none jumps in or out, and a round
     * end does not pull the point inside).
     */
    private static double[] farthest(List<double[]> pts, double[] from) {
        double max = 0;
        for (double[] p : pts) {
            max = Math.max(max, Math.hypot(p[2] - from[0], p[3] - from[1]));
        }
        double sx = 0, sy = 0;
        for (double[] p : pts) {
            double d = Math.hypot(p[2] - from[0], p[3] - from[1]), wt = 1 - (max - d);
            if (wt > 0 && d > 0) {
                sx += wt * (p[2] - from[0]) / d;
                sy += wt * (p[3] - from[1]) / d;
            }
        }
        double len = Math.max(1e-9, Math.hypot(sx, sy));
        return new double[]{from[0] + max * sx / len, from[1] + max * sy / len};
    }

    /**
     * The middle of the points of {@code pts} whose distance from {@code from} is within half a cell
     * of {@code d} ({@code ring}) or at most {@code d}; null when there are none.
     */
    private static double[] middle(List<double[]> pts, double[] from, double d, boolean ring) {
        double sx = 0, sy = 0, n = 0;
        for (double[] p : pts) {
            double e = Math.hypot(p[2] - from[0], p[3] - from[1]);
            if (ring ? Math.abs(e - d) <= 0.5 : e <= d) {
                sx += p[2];
                sy += p[3];
                n++;
            }
        }
        return n == 0 ? null : new double[]{sx / n, sy / n};
    }

    /**
     * The wrist (s, t) where points going on from the forearm widen: the last slab across the
     * forearm's line at most about the forearm's width {@code wF} before one clearly wider (a
     * quarter, and a cell), or null when none is.
     */
    private static double[] widening(List<double[]> pts, double wF) {
        double slab = 2 * STEP, far = 0;
        for (double[] p : pts) {
            far = Math.max(far, p[0]);
        }
        int n = (int) Math.floor(far / slab) + 1, narrow = -1;
        double[] lo = new double[n], hi = new double[n];
        java.util.Arrays.fill(lo, Double.MAX_VALUE);
        java.util.Arrays.fill(hi, -Double.MAX_VALUE);
        for (double[] p : pts) {
            int k = (int) Math.floor(Math.max(0, p[0]) / slab);
            lo[k] = Math.min(lo[k], p[1]);
            hi[k] = Math.max(hi[k], p[1]);
        }
        for (int k = 0; k < n; k++) {
            double span = hi[k] >= lo[k] ? hi[k] - lo[k] : 0;
            if (span <= 1.1 * wF + slab) {
                narrow = k;
            } else if (span > 1.25 * wF + 1 && narrow >= 0) {
                return new double[]{(narrow + 0.5) * slab, 0.5 * (lo[narrow] + hi[narrow])};
            }
        }
        return null;
    }

    /** The middle (s, t) of the points of {@code arm} within {@code gap} of a point of {@code rest}: where a drawn line parts them. */
    private static double[] junction(List<double[]> arm, List<double[]> rest, double gap) {
        double ss = 0, st = 0, k = 0;
        for (double[] a : arm) {
            for (double[] b : rest) {
                if (Math.abs(a[0] - b[0]) <= gap && Math.hypot(a[2] - b[2], a[3] - b[3]) <= gap) {
                    ss += a[0];
                    st += a[1];
                    k++;
                    break;
                }
            }
        }
        return k == 0 ? null : new double[]{ss / k, st / k};
    }

    static int distance(int a, int b) {
        int dr = ((a >> 16) & 255) - ((b >> 16) & 255), dg = ((a >> 8) & 255) - ((b >> 8) & 255), db = (a & 255) - (b & 255);
        return (int) Math.round(Math.sqrt(dr * dr + dg * dg + db * db));
    }

    /** One region of one colour on the grid: its points, whether it reached the disc's rim, whether it touches the line across the arm. */
    private static final class Region {
        final int colour;
        final List<Integer> points = new ArrayList<>();
        boolean closed = true, touchesLine;

        Region(int colour) {
            this.colour = colour;
        }
    }

    /** The disc's grid of quarter cells around the entry, symmetric about it (so a mirrored picture gives the mirrored grid). */
    private static final class Grid {
        final WorkMask m;
        final Ink ink;
        final double[] entry, u;
        final double height;
        final int half, n;
        final int[] label;
        /** Each point's colour, -1 where it is a line, outside the silhouette, the disc or behind the line across the arm, -2 not yet looked at. */
        private final int[] colours;
        final List<Region> regions = new ArrayList<>();

        Grid(WorkMask m, Ink ink, double[] entry, double[] u, double height) {
            this.m = m;
            this.ink = ink;
            this.entry = entry;
            this.u = u;
            this.height = height;
            half = (int) Math.ceil(REACH * height / STEP);
            n = 2 * half + 1;
            label = new int[n * n];
            colours = new int[n * n];
            java.util.Arrays.fill(colours, -2);
            regions.add(null); // ids from 1
        }

        double x(int c) {
            return entry[0] + (c % n - half) * STEP;
        }

        double y(int c) {
            return entry[1] + (c / n - half) * STEP;
        }

        int index(double x, double y) {
            int i = (int) Math.round((x - entry[0]) / STEP) + half, j = (int) Math.round((y - entry[1]) / STEP) + half;
            return i < 0 || j < 0 || i >= n || j >= n ? -1 : j * n + i;
        }

        /** s along the forearm from the entry, t across, and x, y of grid point {@code c}. */
        double[] point(int c) {
            double dx = x(c) - entry[0], dy = y(c) - entry[1];
            return new double[]{dx * u[0] + dy * u[1], -dx * u[1] + dy * u[0], x(c), y(c)};
        }

        boolean inDisc(int c) {
            double dx = x(c) - entry[0], dy = y(c) - entry[1];
            return dx * dx + dy * dy < Math.pow(REACH * height, 2);
        }

        boolean ahead(int c) {
            return (x(c) - entry[0]) * u[0] + (y(c) - entry[1]) * u[1] >= 0;
        }

        boolean covered(int c) {
            return CentreLine.coverage(m, x(c), y(c)) >= 0.5;
        }

        boolean inked(int c) {
            return ink.at(x(c), y(c)) >= ArmOverBody.LINE;
        }

        /** The colour at point {@code c}, or -1 where no region can be (see {@link #colours}). */
        int colour(int c) {
            if (colours[c] == -2) {
                colours[c] = inDisc(c) && ahead(c) && covered(c) && !inked(c) ? Math.max(-1, ink.colour(x(c), y(c))) : -1;
            }
            return colours[c];
        }

        /** The region holding grid point {@code c} (filled now when unseen), or null for a line, the outside, or behind the line across the arm. */
        Region regionAt(int c) {
            if (label[c] == UNSEEN) {
                fill(c);
            }
            return label[c] > 0 ? regions.get(label[c]) : null;
        }

        private void fill(int seed) {
            int colour = colour(seed);
            if (colour < 0) {
                label[seed] = BLOCKED;
                return;
            }
            Region q = new Region(colour);
            regions.add(q);
            int id = regions.size() - 1;
            ArrayDeque<Integer> queue = new ArrayDeque<>();
            label[seed] = id;
            queue.add(seed);
            while (!queue.isEmpty()) {
                int c = queue.poll();
                q.points.add(c);
                int ci = c % n, cj = c / n;
                int[][] next = {{ci + 1, cj}, {ci - 1, cj}, {ci, cj + 1}, {ci, cj - 1}};
                for (int[] p : next) {
                    if (p[0] < 0 || p[1] < 0 || p[0] >= n || p[1] >= n) {
                        q.closed = false;
                        continue;
                    }
                    int d = p[1] * n + p[0];
                    if (!inDisc(d)) {
                        q.closed = false;
                        continue;
                    }
                    if (!ahead(d)) {
                        q.touchesLine = true;
                        continue;
                    }
                    if (label[d] != UNSEEN) {
                        continue;
                    }
                    int k = colour(d);
                    if (k >= 0 && distance(k, colour) <= SAME) {
                        label[d] = id;
                        queue.add(d);
                    }
                }
            }
        }

        /** How far region {@code q} reaches along the forearm. */
        double reach(Region q) {
            double far = -Double.MAX_VALUE;
            for (int c : q.points) {
                far = Math.max(far, point(c)[0]);
            }
            return far;
        }

        /**
         * Adds to {@code hand} the closed regions of {@code colour} reached from it across drawn
         * lines (and the slivers of their blended edges) at most {@code depth} grid steps thick
         * (fingers, a forearm's end of the hand's colour).
         */
        void bridge(List<Region> hand, int colour, int depth) {
            int[] dist = new int[n * n];
            java.util.Arrays.fill(dist, -1);
            ArrayDeque<Integer> queue = new ArrayDeque<>();
            for (Region q : hand) {
                for (int c : q.points) {
                    dist[c] = 0;
                    queue.add(c);
                }
            }
            while (!queue.isEmpty()) {
                int c = queue.poll();
                int ci = c % n, cj = c / n;
                int[][] next = {{ci + 1, cj}, {ci - 1, cj}, {ci, cj + 1}, {ci, cj - 1}};
                for (int[] p : next) {
                    if (p[0] < 0 || p[1] < 0 || p[0] >= n || p[1] >= n) {
                        continue;
                    }
                    int d = p[1] * n + p[0];
                    if (dist[d] >= 0 || !inDisc(d) || !ahead(d) || !covered(d)) {
                        continue;
                    }
                    Region q = inked(d) ? null : regionAt(d);
                    if (q != null && q.closed && !hand.contains(q) && distance(q.colour, colour) <= SAME) {
                        hand.add(q);
                        for (int e : q.points) {
                            dist[e] = 0;
                            queue.add(e);
                        }
                    } else if ((q == null ? inked(d) : q.closed && !large(q)) && dist[c] < depth) {
                        dist[d] = dist[c] + 1; // across a line, or a sliver of its blended edge
                        queue.add(d);
                    }
                }
            }
        }

        /** A region of a hand's size at least (smaller ones are buttons, nails, specks, the blended edges of lines). */
        boolean large(Region q) {
            return q.points.size() * STEP * STEP >= Math.PI * Math.pow(SMALLEST * height, 2);
        }
    }
}
