package org.posegen.picking;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class RayTriangleTest {
    private static final double EPS = 1e-9;
    private final double[] tuv = new double[3];

    /** Triangle (0,0,0) (4,0,0) (0,4,0) in the plane z = 0; rays come down from z = 5. */
    private double down(double x, double y) {
        return RayTriangle.intersect(x, y, 5, 0, 0, -1, 0, 0, 0, 4, 0, 0, 0, 4, 0, tuv);
    }

    @Test
    void hitInsideGivesDistanceAndBarycentrics() {
        double t = down(1, 2);
        assertEquals(5, t, EPS);
        assertEquals(5, tuv[0], EPS);
        assertEquals(0.25, tuv[1], EPS); // u along a->b
        assertEquals(0.5, tuv[2], EPS);  // v along a->c
    }

    @Test
    void missesBesideEachEdge() {
        assertTrue(Double.isNaN(down(-0.01, 1)), "left of edge a-c");
        assertTrue(Double.isNaN(down(1, -0.01)), "below edge a-b");
        assertTrue(Double.isNaN(down(2.01, 2.01)), "beyond the hypotenuse");
        assertTrue(Double.isNaN(down(10, 10)), "far away");
    }

    @Test
    void pointsOnEdgesAndCornersHit() {
        assertEquals(5, down(0, 2), EPS);   // on a-c
        assertEquals(5, down(2, 0), EPS);   // on a-b
        assertEquals(5, down(2, 2), EPS);   // on b-c (u + v = 1)
        assertEquals(5, down(0, 0), EPS);   // corner a
        assertEquals(5, down(4, 0), EPS);   // corner b
        assertEquals(5, down(0, 4), EPS);   // corner c
    }

    @Test
    void rayParallelToThePlaneMisses() {
        double t = RayTriangle.intersect(-1, 1, 0, 1, 0, 0, 0, 0, 0, 4, 0, 0, 0, 4, 0, tuv);
        assertTrue(Double.isNaN(t), "a ray in the triangle's plane is parallel to it");
        t = RayTriangle.intersect(-1, 1, 1, 1, 0, 0, 0, 0, 0, 4, 0, 0, 0, 4, 0, tuv);
        assertTrue(Double.isNaN(t), "a ray above the plane, parallel to it");
    }

    @Test
    void triangleBehindTheOriginMisses() {
        double t = RayTriangle.intersect(1, 1, 5, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 4, 0, tuv);
        assertTrue(Double.isNaN(t));
    }

    @Test
    void bothWindingsHit() {
        double t = RayTriangle.intersect(1, 1, 5, 0, 0, -1, 0, 0, 0, 0, 4, 0, 4, 0, 0, tuv);
        assertEquals(5, t, EPS);
    }

    @Test
    void degenerateTriangleMisses() {
        double t = RayTriangle.intersect(1, 0, 5, 0, 0, -1, 0, 0, 0, 2, 0, 0, 4, 0, 0, tuv);
        assertTrue(Double.isNaN(t), "a triangle with collinear corners has no area");
    }

    @Test
    void obliqueRayHitsWhereItCrossesThePlane() {
        // From (0, 0, 4) towards (1, 1, 0): crosses z = 0 at (1, 1).
        double d = Math.sqrt(1 + 1 + 16);
        double t = RayTriangle.intersect(0, 0, 4, 1 / d, 1 / d, -4 / d, 0, 0, 0, 4, 0, 0, 0, 4, 0, tuv);
        assertEquals(d, t, EPS);
        assertEquals(0.25, tuv[1], EPS);
        assertEquals(0.25, tuv[2], EPS);
    }

    @Test
    void hitWithoutOutputArray() {
        assertEquals(5, RayTriangle.intersect(1, 1, 5, 0, 0, -1, 0, 0, 0, 4, 0, 0, 0, 4, 0, null), EPS);
    }

    @Test
    void lastHitInAFlatListWinsAndReportsItsOwnBarycentrics() {
        // Two overlapping triangles and one elsewhere.
        float[] xy = {0, 0, 10, 0, 0, 10, 2, 2, 8, 2, 2, 8, 20, 20, 30, 20, 20, 30};
        int[] tris = {0, 1, 2, 3, 4, 5, 6, 7, 8};
        Ray r = new Ray().set(3, 3, 1, 0, 0, -1);
        int hit = RayTriangle.lastHit(r, xy, 0f, tris, tuv);
        assertEquals(1, hit, "the later of two overlapping triangles is on top");
        assertEquals(1.0, tuv[0], EPS);
        assertEquals(1.0 / 6, tuv[1], EPS);
        assertEquals(1.0 / 6, tuv[2], EPS);

        assertEquals(0, RayTriangle.lastHit(new Ray().set(1, 1, 1, 0, 0, -1), xy, 0f, tris, tuv));
        assertEquals(-1, RayTriangle.lastHit(new Ray().set(15, 15, 1, 0, 0, -1), xy, 0f, tris, tuv));
        assertEquals(-1, RayTriangle.lastHit(new Ray().set(3, 3, 1, 1, 0, 0), xy, 0f, tris, tuv), "parallel");
        assertEquals(-1, RayTriangle.lastHit(new Ray().set(3, 3, -1, 0, 0, -1), xy, 0f, tris, tuv), "behind");
    }

    @Test
    void flatAndGeneralFormsAgreeOnAGrid() {
        float[] xy = {0, 0, 4, 0, 0, 4};
        int[] tris = {0, 1, 2};
        for (double x = -1; x <= 5; x += 0.25) {
            for (double y = -1; y <= 5; y += 0.25) {
                boolean general = !Double.isNaN(down(x, y));
                boolean flat = RayTriangle.lastHit(new Ray().set(x, y, 5, 0, 0, -1), xy, 0f, tris, null) == 0;
                assertEquals(general, flat, "at (" + x + ", " + y + ")");
                assertEquals(x >= 0 && y >= 0 && x + y <= 4, general, "at (" + x + ", " + y + ")");
            }
        }
        assertFalse(Double.isNaN(down(0.5, 0.5)));
    }
}
