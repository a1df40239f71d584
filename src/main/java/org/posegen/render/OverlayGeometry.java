package org.posegen.render;

import java.util.Arrays;

/** Geometry for what is drawn over the picture: bone kites and wireframe edges. No GL here. */
final class OverlayGeometry {
    /** Where a bone is widest, as a fraction of its length from the start. */
    static final float KITE_WIDE_AT = 0.15f;
    /** Half the width of a bone at its widest, as a fraction of its length. */
    static final float KITE_HALF_WIDTH = 0.09f;

    private OverlayGeometry() {
    }

    /**
     * The four corners of a bone's kite, in outline order: start, left wing, end, right wing
     * ("left" is the side of the normal (-dy, dx)). The wings sit at {@link #KITE_WIDE_AT} of the
     * length from the start, {@link #KITE_HALF_WIDTH} of the length off the axis, but at least
     * {@code minHalfWidth}.
     *
     * @param out receives 8 floats (x y per corner)
     * @return false, writing nothing, if the bone has no length
     */
    static boolean kite(float x0, float y0, float x1, float y1, float minHalfWidth, float[] out) {
        float dx = x1 - x0;
        float dy = y1 - y0;
        float length = (float) Math.sqrt(dx * dx + dy * dy);
        if (!(length > 1e-6f)) {
            return false;
        }
        float half = Math.max(length * KITE_HALF_WIDTH, minHalfWidth) / length;
        float wx = x0 + dx * KITE_WIDE_AT;
        float wy = y0 + dy * KITE_WIDE_AT;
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

    /**
     * The distinct undirected edges of a triangle list, two vertex indices each, smaller index
     * first, sorted. Allocates; meant for mesh changes, not frames.
     */
    static int[] uniqueEdges(int[] triangles) {
        long[] keys = new long[triangles.length];
        for (int t = 0; t < triangles.length; t += 3) {
            for (int k = 0; k < 3; k++) {
                int a = triangles[t + k];
                int b = triangles[t + (k + 1) % 3];
                int lo = Math.min(a, b);
                int hi = Math.max(a, b);
                keys[t + k] = ((long) lo << 32) | (hi & 0xFFFFFFFFL);
            }
        }
        Arrays.sort(keys);
        int count = 0;
        for (int i = 0; i < keys.length; i++) {
            if (i == 0 || keys[i] != keys[i - 1]) {
                keys[count++] = keys[i];
            }
        }
        int[] edges = new int[count * 2];
        for (int i = 0; i < count; i++) {
            edges[2 * i] = (int) (keys[i] >>> 32);
            edges[2 * i + 1] = (int) keys[i];
        }
        return edges;
    }
}
