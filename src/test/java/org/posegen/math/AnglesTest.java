package org.posegen.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class AnglesTest {
    private static final double EPS = 1e-12;

    private static double deg(double sx, double sy, double ex, double ey) {
        return Math.toDegrees(Angles.boneAngle(sx, sy, ex, ey));
    }

    @Test
    void axisDirectionsOnScreen() {
        // picture pixels: y grows downwards, so "up" on screen is a smaller y
        assertEquals(0, deg(10, 10, 20, 10), 1e-9);
        assertEquals(90, deg(10, 10, 10, 0), 1e-9);
        assertEquals(180, deg(10, 10, 0, 10), 1e-9);
        assertEquals(270, deg(10, 10, 10, 20), 1e-9); // pointing down is 270, not 90
    }

    @Test
    void allFourQuadrants() {
        assertEquals(45, deg(0, 0, 1, -1), 1e-9);   // up-right
        assertEquals(135, deg(0, 0, -1, -1), 1e-9); // up-left
        assertEquals(225, deg(0, 0, -1, 1), 1e-9);  // down-left
        assertEquals(315, deg(0, 0, 1, 1), 1e-9);   // down-right
        assertEquals(30, deg(0, 0, Math.cos(Math.toRadians(30)), -Math.sin(Math.toRadians(30))), 1e-9);
        assertEquals(300, deg(0, 0, Math.cos(Math.toRadians(300)), -Math.sin(Math.toRadians(300))), 1e-9);
    }

    @Test
    void zeroLengthBoneHasNoAngle() {
        assertThrows(IllegalArgumentException.class, () -> Angles.boneAngle(1, 1, 1, 1));
    }

    @Test
    void shortestRotationCrossesZero() {
        assertEquals(Math.toRadians(20), Angles.shortestRotation(Math.toRadians(350), Math.toRadians(10)), EPS);
        assertEquals(Math.toRadians(-20), Angles.shortestRotation(Math.toRadians(10), Math.toRadians(350)), EPS);
        assertEquals(Math.toRadians(90), Angles.shortestRotation(0, Math.toRadians(90)), EPS);
        assertEquals(Math.toRadians(-90), Angles.shortestRotation(Math.toRadians(90), 0), EPS);
        assertEquals(Math.PI, Angles.shortestRotation(0, Math.PI), EPS);
        assertEquals(0, Angles.shortestRotation(Math.toRadians(720), 0), 1e-9);
    }

    @Test
    void normalizeWrapsIntoOneTurn() {
        assertEquals(Math.toRadians(10), Angles.normalize(Math.toRadians(370)), 1e-12);
        assertEquals(Math.toRadians(350), Angles.normalize(Math.toRadians(-10)), 1e-12);
    }
}
