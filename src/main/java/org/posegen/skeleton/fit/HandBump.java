package org.posegen.skeleton.fit;

/**
 * Where the hand of an arm hanging against the body ends, from the body's outline on that side: a
 * hand sticks out a little beside the hip or the thigh, so going down the outline the outermost
 * edge bulges out and then steps back in to the leg below it. The hand's end is the lowest row,
 * within an arm's reach below the shoulder line, whose outline stands out by a good part of an arm
 * half width from the outline at most an arm half width below it (a step in, not a slope), and
 * which bulges out from the outline a hand's length above it (a hand, not a hem). Cell coordinates of one {@link WorkMask}; static.
 */
final class HandBump {
    /** The hand's end is looked for this far below the shoulder line, as fractions of the height. */
    static final double NEAREST = 0.22, FARTHEST = 0.42;
    /** The outline must step in by this many arm half widths below the hand (and at least a cell and a half). */
    static final double STEP = 0.4;
    /** The rows above a hand's end searched for the outline it bulges out from, as a fraction of the height (twice a hand). */
    static final double HAND_ROWS = 0.12;
    /** A hand bulges out by at least this many arm half widths. */
    static final double BULGE = 0.35;

    private HandBump() {
    }

    /**
     * The row (cell y, between cells) where the hand on {@code side} (-1 the picture's left, +1 its
     * right of {@code xMid}) ends, or NaN when the outline shows no hand sticking out.
     */
    static double end(WorkMask m, int side, double xMid, double shoulderY, double height, double rArm) {
        int y0 = (int) Math.floor(shoulderY + NEAREST * height), y1 = (int) Math.floor(shoulderY + FARTHEST * height);
        int below = (int) Math.ceil(Math.max(3, rArm)); // the rows in which the outline steps in below a hand
        double step = Math.max(1.5, STEP * rArm);
        double[] out = new double[y1 + below + 2 - y0];
        for (int y = y0; y < y0 + out.length; y++) {
            out[y - y0] = outwards(m, y, side, xMid);
        }
        for (int y = y1; y >= y0; y--) {
            double o = out[y - y0];
            if (Double.isNaN(o)) {
                continue;
            }
            double least = Double.POSITIVE_INFINITY; // the outline just below, where it goes farthest in
            for (int k = 1; k <= below; k++) {
                double b = out[y - y0 + k];
                least = Double.isNaN(b) ? least : Math.min(least, b);
            }
            if (o - least >= step) {
                return bulges(m, side, xMid, y, height, rArm) ? y + 1 : Double.NaN;
            }
        }
        return Double.NaN;
    }

    /**
     * True when the outline just above row {@code end} bulges out from the outline a hand's length
     * higher up (the forearm, or a wider torso's corner above): a hand, not the hem of a coat over a
     * skirt, which steps in below an outline running straight down to it.
     */
    private static boolean bulges(WorkMask m, int side, double xMid, int end, double height, double rArm) {
        double peak = Double.NEGATIVE_INFINITY, low = Double.POSITIVE_INFINITY;
        for (int y = (int) Math.floor(end - HAND_ROWS * height); y <= end; y++) {
            double o = outwards(m, y, side, xMid);
            if (!Double.isNaN(o)) {
                if (y >= end - 0.5 * HAND_ROWS * height) {
                    peak = Math.max(peak, o);
                } else {
                    low = Math.min(low, o);
                }
            }
        }
        return peak - low >= BULGE * rArm;
    }

    /**
     * How far out the outline of row {@code y} lies on {@code side}, in cells from the middle (its
     * outermost opaque cell, plus the part-opaque fraction of the cell beyond it), or NaN when the row
     * is empty on that side.
     */
    static double outwards(WorkMask m, int y, int side, double xMid) {
        if (y < 0 || y >= m.h) {
            return Double.NaN;
        }
        double edge = Cuts.outermost(m, y, side, xMid);
        if (Double.isNaN(edge)) {
            return Double.NaN;
        }
        int beyond = side < 0 ? (int) edge - 1 : (int) edge;
        double extra = beyond < 0 || beyond >= m.w ? 0 : Math.min(0.5, m.coverage[y * m.w + beyond]);
        return side * (edge - xMid) + extra;
    }
}
