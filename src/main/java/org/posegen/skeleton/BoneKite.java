package org.posegen.skeleton;

/**
 * How a bone is shown and picked: a flat kite (the thesis's pyramid seen from above) from its start
 * to its end. The renderer draws it and the picker tests it, so both use this one definition.
 * Static and allocation free.
 */
public final class BoneKite {
    /** Where a bone is widest, as a fraction of its length from the start. */
    public static final float WIDE_AT = 0.15f;
    /** Half the width of a bone at its widest, as a fraction of its length. */
    public static final float HALF_WIDTH = 0.09f;

    /**
     * The four corners of a bone's kite, in outline order: start, left wing, end, right wing
     * ("left" is the side of the normal (-dy, dx)). The wings sit at {@link #WIDE_AT} of the
     * length from the start, {@link #HALF_WIDTH} of the length off the axis, but at least
     * {@code minHalfWidth}.
     *
     * @param out receives 8 floats (x y per corner)
     * @return false, writing nothing, if the bone has no length
     */
    public static boolean kite(float x0, float y0, float x1, float y1, float minHalfWidth, float[] out) {
        float dx = x1 - x0;
        float dy = y1 - y0;
        float length = (float) Math.sqrt(dx * dx + dy * dy);
        if (!(length > 1e-6f)) {
            return false;
        }
        float half = Math.max(length * HALF_WIDTH, minHalfWidth) / length;
        float wx = x0 + dx * WIDE_AT;
        float wy = y0 + dy * WIDE_AT;
        // (nx, ny) = (-dy, dx) * half: the normal scaled to the half width
        float nx = -dy * half;
        float ny = dx * half;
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

    private BoneKite() {
    }
}
