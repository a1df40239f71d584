package org.posegen.skeleton.fit;

/**
 * Separations a biped must have that its silhouette does not show, made as cuts: lines of cells of
 * a {@link WorkMask} made background, so that the medial skeleton then finds the limb as a branch
 * of its own. A hand on the hip closes a loop around a hole between arm and torso: a short cut
 * down from the hole's lowest point to the outside opens it where the hand rejoins the body. An arm
 * lying along the body is cut free two arm half widths inside the body's outline on its side, from
 * below the armpit down to where its hand ends, then out to the outline. Legs drawn together are
 * parted by a cut down the middle of the lower body. Cell coordinates (cell centres at i + 0.5);
 * each method marks cells in a caller's array and allocates only its scratch.
 */
final class Cuts {
    /** A loop is only opened by a cut at most this fraction of the character's height long. */
    static final double MAX_LOOP_CUT = 0.12;
    /**
     * A cell less opaque than this counts as part of a gap when looking for loops: a gap between arm
     * and body thinner than a cell leaves cells only partly opaque, not background.
     */
    static final double GAP = 0.8;

    /** The cuts made so far and which limbs they freed. */
    static final class Plan {
        final boolean[] cells;
        /** The cells of the cuts opening loops (hands on hips). */
        final boolean[] loops;
        /** The lowest point of each hole a loop cut opened (x, y), where an arm around it rejoins the body. */
        final java.util.List<double[]> loopEnds = new java.util.ArrayList<>();
        /** Arms cut free along the body, by side (0 = picture's left), and legs parted by a cut. */
        final boolean[] alongBody = new boolean[2];
        /** Each side's cut along the body (null when none), apart from {@link #cells}, so that it can be made again shorter. */
        final boolean[][] along = new boolean[2][];
        /** Each side's cut along the body: the middle x, the first row, the inset it was made with and the last row. */
        final double[][] alongAt = new double[2][];
        /** The elbow's row of a forearm found over the body, by side (NaN: none): the cut along the body ends there. */
        final double[] elbowOver = {Double.NaN, Double.NaN};
        boolean legs;
        /** The row the legs' cut starts from going up (where they part, or their feet): below it the silhouette shows them apart. */
        double legsFrom = Double.NaN;
        /** The hips' row a garment holding both legs shows ({@link HiddenHips}), NaN until one is found: later passes keep it. */
        double hiddenHips = Double.NaN;
        int passes;

        Plan(int n) {
            cells = new boolean[n];
            loops = new boolean[n];
        }

        /** Cuts the arm on {@code side} free along the body of {@code m} down to row {@code y1} (replacing an earlier such cut). */
        void alongBody(WorkMask m, int side, double xMid, double y0, double y1, double inset) {
            alongBody[side] = true;
            along[side] = new boolean[cells.length];
            alongAt[side] = new double[]{xMid, y0, inset, y1};
            Cuts.alongBody(m, along[side], 2 * side - 1, xMid, y0, y1, inset);
        }

        /** Every cell cut: the loops', the legs' and the arms' along the body. */
        boolean[] all() {
            boolean[] a = cells.clone();
            for (boolean[] side : along) {
                for (int i = 0; side != null && i < a.length; i++) {
                    a[i] |= side[i];
                }
            }
            return a;
        }

        boolean any() {
            for (boolean c : all()) {
                if (c) {
                    return true;
                }
            }
            return false;
        }
    }

    /**
     * Thrown by a pass that found a limb the silhouette does not separate, with the cut to make: the
     * message says what was missing, for the refusal should no cut help.
     */
    static final class Needed extends RuntimeException {
        Needed(String message) {
            super(message, null, false, false);
        }
    }

    private Cuts() {
    }

    /**
     * Opens each loop an arm makes with the body: from the lowest point of each hole below the head,
     * the shortest straight cut within 80 degrees of straight down that reaches the outside or
     * another hole (never back into its own), when it is short.
     */
    static void loops(WorkMask m, double top, double height, Plan plan) {
        int w = m.w, h = m.h;
        boolean[] out = new boolean[m.in.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = m.coverage[i] < GAP;
        }
        Components c = Components.of(out, w, h);
        boolean[] outside = new boolean[out.length];
        for (int i = 0; i < out.length; i++) {
            int id = c.label[i];
            outside[i] = id != 0 && (c.box[4 * id] == 0 || c.box[4 * id + 1] == 0 || c.box[4 * id + 2] == w - 1 || c.box[4 * id + 3] == h - 1);
        }
        for (int id = 1; id <= c.count(); id++) {
            int[] b = c.box;
            int bx0 = b[4 * id], by0 = b[4 * id + 1], bx1 = b[4 * id + 2], by = b[4 * id + 3];
            boolean border = bx0 == 0 || by0 == 0 || bx1 == w - 1 || by == h - 1;
            boolean kept = false, large = Math.max(bx1 - bx0, by - by0) + 1 >= 0.06 * height;
            for (int i = 0; i < out.length && !kept; i++) {
                kept = c.label[i] == id && !m.in[i];
            }
            if (border || by0 < top + 0.15 * height || !(kept || large)) {
                continue;
            }
            double sx = 0, n = 0;
            for (int x = bx0; x <= bx1; x++) {
                if (c.label[by * w + x] == id) {
                    sx += x + 0.5;
                    n++;
                }
            }
            double x0 = sx / n, y0 = by + 0.5;
            double best = MAX_LOOP_CUT * height, bestA = Double.NaN;
            for (int deg = 0; deg <= 80; deg += 5) {
                for (int sign = -1; sign <= 1; sign += 2) {
                    double a = Math.toRadians(sign * deg), dx = Math.sin(a), dy = Math.cos(a);
                    double len = ray(m, c, outside, id, x0, y0, dx, dy, best);
                    if (len < best) {
                        best = len;
                        bestA = a;
                    }
                    if (deg == 0) {
                        break;
                    }
                }
            }
            if (!Double.isNaN(bestA)) {
                for (int i = 0; i < out.length; i++) { // a gap thinner than a cell is only partly transparent: cut it too
                    if (c.label[i] == id && m.in[i]) {
                        plan.cells[i] = true;
                        plan.loops[i] = true;
                    }
                }
                plan.loopEnds.add(new double[]{x0, y0 + 0.5});
                double x1 = x0 + best * Math.sin(bestA), y1 = y0 + best * Math.cos(bestA);
                segment(m, plan.cells, x0, y0, x1, y1);
                segment(m, plan.loops, x0, y0, x1, y1);
            }
        }
    }

    /** The distance along (dx, dy) from a hole to the first outside cell or other hole, or {@code max} when there is none nearer or the way leads back into the hole. */
    private static double ray(WorkMask m, Components c, boolean[] outside, int hole, double x, double y, double dx, double dy, double max) {
        boolean left = false;
        for (double t = 0; t < max; t += 0.25) {
            int cx = (int) Math.floor(x + t * dx), cy = (int) Math.floor(y + t * dy);
            if (cx < 0 || cy < 0 || cx >= m.w || cy >= m.h) {
                return t;
            }
            int i = cy * m.w + cx;
            if (c.label[i] != hole) {
                left = true;
            } else if (left) {
                return max;
            }
            if (left && (outside[i] || (c.label[i] != 0 && c.label[i] != hole))) {
                return t;
            }
        }
        return max;
    }

    /**
     * Frees an arm drawn along the body on {@code side} (-1 the picture's left, +1 its right): a cut
     * {@code inset} cells inside the outermost opaque cell of each row from {@code y0} down to
     * {@code y1}, then out through the outline at {@code y1}, so the strip outside it hangs from the
     * shoulder with the hand at its lower end.
     */
    static void alongBody(WorkMask m, boolean[] cut, int side, double xMid, double y0, double y1, double inset) {
        double px = Double.NaN, py = Double.NaN;
        for (int y = (int) Math.floor(y0); y <= (int) Math.floor(y1) && y < m.h; y++) {
            double edge = outermost(m, y, side, xMid);
            if (Double.isNaN(edge)) {
                continue;
            }
            double x = edge - side * inset, cy = y + 0.5;
            if (!Double.isNaN(px)) {
                segment(m, cut, px, py, x, cy);
            }
            px = x;
            py = cy;
        }
        if (!Double.isNaN(px)) {
            segment(m, cut, px, py, px + side * (inset + 2), py);
        }
    }

    /**
     * The arc length at which an arm's path ends: for an arm cut free along the body ({@code at}, the
     * cut's {@link Plan#alongAt}, else null), where the path comes within a half width {@code r} of
     * the cut's last row, plus that half width: the path's last cells may curl along the cut's turn
     * out to the outline, into one corner or the other of the strip's end as the outline shifts by
     * part of a cell (a wrist placed from the path's end moved 13 cells between a figure and the same
     * figure drawn at twice the size).
     */
    static double armEnd(Trace t, double[] at, double r) {
        if (at == null) {
            return t.length();
        }
        double y = at[3] - r;
        for (int i = 1; i < t.size(); i++) {
            if (t.y[i] >= y && t.y[i - 1] < y) { // between path points, so the end moves smoothly with the outline
                double f = (y - t.y[i - 1]) / (t.y[i] - t.y[i - 1]);
                return Math.min(t.length(), t.s[i - 1] + f * (t.s[i] - t.s[i - 1]) + r);
            }
        }
        return t.length();
    }

    /** The outer edge (a cell boundary) of the outermost opaque cell of row {@code y} on {@code side} of {@code xMid}, or NaN. */
    static double outermost(WorkMask m, int y, int side, double xMid) {
        if (side < 0) {
            for (int x = 0; x < xMid && x < m.w; x++) {
                if (m.in[y * m.w + x]) {
                    return x;
                }
            }
        } else {
            for (int x = m.w - 1; x >= xMid && x >= 0; x--) {
                if (m.in[y * m.w + x]) {
                    return x + 1;
                }
            }
        }
        return Double.NaN;
    }

    /**
     * Parts legs drawn together: a cut up the middle of the lower body (the middle of the opaque run
     * of each row, followed up from {@code x}) from row {@code yBottom}, and below it out to the
     * outside, up to row {@code yTop}.
     */
    static void legs(WorkMask m, boolean[] cut, double x, double yBottom, double yTop) {
        double px = Double.NaN, py = Double.NaN;
        for (int y = (int) Math.floor(yBottom); y >= (int) Math.ceil(yTop) && y >= 0; y--) {
            int cx = (int) Math.floor(x);
            if (y >= m.h || cx < 0 || cx >= m.w || !m.in[y * m.w + cx]) {
                continue;
            }
            double cy = y + 0.5;
            x = BodyShape.runMiddle(m, new double[]{x, cy});
            if (Double.isNaN(px)) {
                segment(m, cut, x, cy, x, cy + 3); // out through whatever lies below
            } else {
                segment(m, cut, px, py, x, cy);
            }
            px = x;
            py = cy;
        }
    }

    /** Marks the opaque cells whose centre lies within 0.75 cells of a segment (no 8-connected step crosses it). */
    static void segment(WorkMask m, boolean[] cut, double x0, double y0, double x1, double y1) {
        int xa = (int) Math.floor(Math.min(x0, x1) - 1), xb = (int) Math.ceil(Math.max(x0, x1) + 1);
        int ya = (int) Math.floor(Math.min(y0, y1) - 1), yb = (int) Math.ceil(Math.max(y0, y1) + 1);
        double ex = x1 - x0, ey = y1 - y0, l2 = ex * ex + ey * ey;
        for (int y = Math.max(0, ya); y <= Math.min(m.h - 1, yb); y++) {
            for (int x = Math.max(0, xa); x <= Math.min(m.w - 1, xb); x++) {
                double vx = x + 0.5 - x0, vy = y + 0.5 - y0;
                double t = l2 <= 0 ? 0 : Math.max(0, Math.min(1, (vx * ex + vy * ey) / l2));
                double dx = vx - t * ex, dy = vy - t * ey;
                if (dx * dx + dy * dy <= 0.5625 && m.in[y * m.w + x]) {
                    cut[y * m.w + x] = true;
                }
            }
        }
    }
}
