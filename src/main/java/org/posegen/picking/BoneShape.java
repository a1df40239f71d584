package org.posegen.picking;

/**
 * The pickable shapes, as the renderer draws them: a bone is a kite (a flat pyramid) from its start
 * to its end, widest at {@link #WIDE_AT} of its length, {@link #HALF_WIDTH} of its length off the
 * axis but at least a minimum half width (the same proportions as {@code render.OverlayGeometry});
 * a control point is a square around its position. Each is two triangles over four corners,
 * corners (0, 1, 2) and (0, 2, 3). Static and allocation free.
 */
public final class BoneShape {
    /** Where a bone is widest, as a fraction of its length from the start. */
    public static final float WIDE_AT = 0.15f;
    /** Half the width of a bone at its widest, as a fraction of its length. */
    public static final float HALF_WIDTH = 0.09f;

    private BoneShape() {
    }

    /**
     * The four corners of a bone's kite in outline order: start, left wing, end, right wing.
     *
     * @param minHalfWidth least half width, in picture pixels
     * @param out          receives 8 floats (x y per corner)
     * @return false, writing nothing, if the bone has no length
     */
    public static boolean kite(float x0, float y0, float x1, float y1, float minHalfWidth, float[] out) {
        float dx = x1 - x0, dy = y1 - y0;
        float length = (float) Math.sqrt(dx * dx + dy * dy);
        if (!(length > 1e-6f)) {
            return false;
        }
        float half = Math.max(length * HALF_WIDTH, minHalfWidth) / length;
        float wx = x0 + dx * WIDE_AT, wy = y0 + dy * WIDE_AT;
        float nx = -dy * half, ny = dx * half;
        out[0] = x0;
        out[1] = y0;
        out[2] = wx + nx;
        out[3] = wy + ny;
        out[4] = x1;
        out[5] = y1;
        out[6] = wx - nx;
        out[7] = wy - ny;
        return true;
    }

    /** The four corners of the square of side {@code side} centred on (x, y), clockwise from top-left. */
    public static void square(float x, float y, float side, float[] out) {
        float h = side / 2;
        out[0] = x - h;
        out[1] = y - h;
        out[2] = x + h;
        out[3] = y - h;
        out[4] = x + h;
        out[5] = y + h;
        out[6] = x - h;
        out[7] = y + h;
    }
}
