package org.posegen.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class GeometryTest {
    private static final double EPS = 1e-12;

    @Test
    void pointBesideTheInteriorUsesThePerpendicularDistance() {
        // segment (0,0)-(10,0); point above its middle
        assertEquals(Geometry.SegmentPart.INTERIOR, Geometry.nearestPart(4, 3, 0, 0, 10, 0));
        assertEquals(3.0, Geometry.pointSegmentDistance(4, 3, 0, 0, 10, 0), EPS);
        // a slanted segment: distance of (0,10) to the line x = y through (0,0)-(10,10)
        assertEquals(10 / Math.sqrt(2), Geometry.pointSegmentDistance(0, 10, 0, 0, 10, 10), EPS);
    }

    @Test
    void pointBeyondTheEndUsesTheEndPoint() {
        assertEquals(Geometry.SegmentPart.END, Geometry.nearestPart(13, 4, 0, 0, 10, 0));
        assertEquals(5.0, Geometry.pointSegmentDistance(13, 4, 0, 0, 10, 0), EPS);
    }

    @Test
    void pointBeforeTheStartUsesTheStartPoint() {
        assertEquals(Geometry.SegmentPart.START, Geometry.nearestPart(-3, -4, 0, 0, 10, 0));
        assertEquals(5.0, Geometry.pointSegmentDistance(-3, -4, 0, 0, 10, 0), EPS);
    }

    @Test
    void distanceIsSymmetricInTheSegmentsDirection() {
        for (double[] p : new double[][]{{-5, 2}, {3, 7}, {20, -1}, {5, 0}}) {
            assertEquals(Geometry.pointSegmentDistanceSq(p[0], p[1], 1, 2, 9, 4),
                    Geometry.pointSegmentDistanceSq(p[0], p[1], 9, 4, 1, 2), 1e-9);
        }
    }

    @Test
    void zeroLengthSegmentIsAPoint() {
        assertEquals(25.0, Geometry.pointSegmentDistanceSq(3, 4, 0, 0, 0, 0), EPS);
    }
}
