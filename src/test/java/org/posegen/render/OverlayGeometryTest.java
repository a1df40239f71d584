package org.posegen.render;

import org.junit.jupiter.api.Test;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class OverlayGeometryTest {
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
