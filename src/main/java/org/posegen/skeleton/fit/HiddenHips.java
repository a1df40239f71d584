package org.posegen.skeleton.fit;

/**
 * Where hips lie that a garment holding both legs hides (a skirt, a dress's skirt under a coat,
 * trousers drawn as one piece): the legs part far below where hips usually are, and the garment
 * they leave goes on up above that parting, across the body, in one colour. A person puts the hips
 * at the top of the legs, which is about where that garment begins: the first change of colour going up
 * from inside it (a coat's hem, a shirt's bottom), found on three columns across the body (the
 * middle and each leg's), which must agree, so that a button or a hand over the garment does not
 * count. The top is only believed between 0.2 and 0.45 of the height below the shoulder line; a
 * garment that goes on up beyond that (a dress from the shoulders, a robe) shows no hips, and the
 * caller keeps a person's proportions. Cell coordinates of one {@link WorkMask}; static.
 */
final class HiddenHips {
    /** The garment's top is believed this far below the shoulder line, as fractions of the height. */
    static final double NEAREST = 0.2, FARTHEST = 0.45;
    /** Two colours differ when a channel differs by more than this (0..255). */
    static final int DIFFERENT = 48;
    private static final double STEP = 0.25;

    private HiddenHips() {
    }

    /**
     * The row of the hips a garment hides, or NaN when none shows them: half a leg half width above
     * the top of the garment the legs {@code a} and {@code b} leave at row {@code parting}, looked
     * for along the middle {@code xMid} between them and along each leg (its path, or a half width
     * beside the middle); {@code r} is the legs' half width.
     */
    static double hips(WorkMask m, Ink ink, Trace a, Trace b, double xMid, double parting, double shoulderY, double height, double r) {
        double y0 = Math.min(parting - r, shoulderY + FARTHEST * height);
        double[] pa = BodyShape.pointAtHeight(a, y0), pb = BodyShape.pointAtHeight(b, y0);
        double xa = pa == null || Math.abs(pa[0] - xMid) < 0.5 * r ? xMid - r : pa[0];
        double xb = pb == null || Math.abs(pb[0] - xMid) < 0.5 * r ? xMid + r : pb[0];
        // the joints half a leg half width above the garment's top: a skirt's top under a coat is
        // about at the hips, trousers' top under a shirt a leg half width below them
        return top(m, ink, new double[]{xa, xMid, xb}, parting, shoulderY, height, r) - 0.5 * r;
    }

    /**
     * The row where the garment holding both legs begins, or NaN when none shows.
     *
     * @param xs        the columns to look along: the middle between the legs and each leg's
     * @param parting   the row where the legs part (the top of the gap between them, or the feet)
     * @param shoulderY the shoulder line's row
     * @param r         the legs' half width
     */
    private static double top(WorkMask m, Ink ink, double[] xs, double parting, double shoulderY, double height, double r) {
        double y0 = Math.min(parting - r, shoulderY + FARTHEST * height), yMin = shoulderY + NEAREST * height;
        double[] tops = new double[xs.length];
        for (int k = 0; k < xs.length; k++) {
            tops[k] = columnTop(m, ink, xs[k], y0, yMin);
        }
        java.util.Arrays.sort(tops); // NaN last
        int n = tops.length, mid = n / 2;
        if (n < 3 || Double.isNaN(tops[mid]) || tops[mid] > y0 - r) {
            return Double.NaN;
        }
        // a line across the body: the middle column and one other agree within a leg half width
        boolean agree = Math.abs(tops[mid] - tops[mid - 1]) <= r || (!Double.isNaN(tops[mid + 1]) && Math.abs(tops[mid + 1] - tops[mid]) <= r);
        return agree ? tops[mid] : Double.NaN;
    }

    /** The first row going up column {@code x} from {@code y0} whose colour differs from the one at {@code y0}, or NaN above {@code yMin} or off the body. */
    private static double columnTop(WorkMask m, Ink ink, double x, double y0, double yMin) {
        int ref = ink.colour(x, y0);
        if (ref < 0 || differ(ref, ink.colour(x, y0 - 1))) {
            return Double.NaN; // not inside one colour there
        }
        for (double y = y0 - STEP; y >= yMin; y -= STEP) {
            int c = ink.colour(x, y);
            if (c < 0 || CentreLine.coverage(m, x, y) < 0.5) {
                return Double.NaN;
            }
            if (differ(ref, c)) {
                return y;
            }
        }
        return Double.NaN;
    }

    private static boolean differ(int a, int b) {
        if (a < 0 || b < 0) {
            return true;
        }
        for (int shift = 0; shift <= 16; shift += 8) {
            if (Math.abs(((a >> shift) & 255) - ((b >> shift) & 255)) > DIFFERENT) {
                return true;
            }
        }
        return false;
    }
}
