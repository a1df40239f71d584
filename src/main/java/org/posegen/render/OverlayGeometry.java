package org.posegen.render;

import java.util.Arrays;

/** Geometry for what is drawn over the picture: wireframe edges (bone kites are {@code skeleton.BoneKite}). No GL here. */
final class OverlayGeometry {
    private OverlayGeometry() {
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
