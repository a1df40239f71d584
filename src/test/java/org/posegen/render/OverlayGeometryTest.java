package org.posegen.render;

import org.junit.jupiter.api.Test;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

class OverlayGeometryTest {
    private static final float EPS = 1e-4f;

    @Test
    void kiteIsWidestNearTheStart() {
        float[] k = new float[8];
        assertTrue(OverlayGeometry.kite(10, 20, 110, 20, 0, k));
        assertArrayEquals(new float[] {10, 20, 25, 29, 110, 20, 25, 11}, k, EPS);
        // the wings sit at 15 % of the length, 9 % off the axis, on both sides
        float along = k[2] - 10;
        assertEquals(OverlayGeometry.KITE_WIDE_AT * 100, along, EPS);
        assertTrue(along < 50, "wide part nearer the start than the end");
    }

    @Test
    void kiteFollowsTheBoneDirection() {
        float[] k = new float[8];
        assertTrue(OverlayGeometry.kite(0, 0, 0, -50, 0, k)); // pointing up (y down)
        assertArrayEquals(new float[] {0, 0, 4.5f, -7.5f, 0, -50, -4.5f, -7.5f}, k, EPS);
        // wings are symmetric about the axis and perpendicular to it
        assertTrue(OverlayGeometry.kite(3, 4, 33, 44, 0, k));
        float mx = (k[2] + k[6]) / 2;
        float my = (k[3] + k[7]) / 2;
        assertEquals(3 + 30 * 0.15f, mx, EPS);
        assertEquals(4 + 40 * 0.15f, my, EPS);
        float dot = (k[2] - k[6]) * 30 + (k[3] - k[7]) * 40;
        assertEquals(0, dot, 1e-3f);
    }

    @Test
    void shortKiteKeepsMinimumWidth() {
        float[] k = new float[8];
        assertTrue(OverlayGeometry.kite(0, 0, 10, 0, 3, k));
        assertEquals(3, k[3], EPS);
        assertEquals(-3, k[7], EPS);
    }

    @Test
    void zeroLengthBoneHasNoKite() {
        float[] k = {7, 7, 7, 7, 7, 7, 7, 7};
        assertFalse(OverlayGeometry.kite(5, 5, 5, 5, 2, k));
        assertArrayEquals(new float[] {7, 7, 7, 7, 7, 7, 7, 7}, k, "untouched");
    }

    @Test
    void uniqueEdgesOfGridCountEachEdgeOnce() {
        CanvasMesh mesh = CanvasBuilder.build(20, 20, 2, 2, null); // 3x3 vertices, 8 triangles
        int[] edges = OverlayGeometry.uniqueEdges(mesh.triangles());
        // 6 horizontal + 6 vertical + 4 diagonals
        assertEquals(16 * 2, edges.length);
        for (int i = 0; i < edges.length; i += 2) {
            assertTrue(edges[i] < edges[i + 1], "smaller index first");
            if (i > 0) {
                long prev = (long) edges[i - 2] << 32 | edges[i - 1];
                long cur = (long) edges[i] << 32 | edges[i + 1];
                assertTrue(prev < cur, "sorted and distinct");
            }
        }
    }

    @Test
    void uniqueEdgesOfEmptyMeshIsEmpty() {
        assertEquals(0, OverlayGeometry.uniqueEdges(new int[0]).length);
    }
}
