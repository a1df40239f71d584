package org.posegen.math;

/** The bounding box of points given as x y pairs, in whatever units they are in. */
public final class Bounds {
    private Bounds() {
    }

    /**
     * The box {minX, minY, maxX, maxY} of x y pairs (a new array; for no points the box is inverted:
     * min {@code Double.MAX_VALUE}, max {@code -Double.MAX_VALUE}).
     */
    public static double[] of(float[] xy) {
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int v = 0; v < xy.length / 2; v++) {
            b[0] = Math.min(b[0], xy[2 * v]);
            b[1] = Math.min(b[1], xy[2 * v + 1]);
            b[2] = Math.max(b[2], xy[2 * v]);
            b[3] = Math.max(b[3], xy[2 * v + 1]);
        }
        return b;
    }
}
