package org.posegen.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class Affine2Test {
    private static final double EPS = 1e-9;

    @Test
    void rotationAboutAPivotKeepsThePivotAndTurnsCounterClockwiseOnScreen() {
        Affine2 r = new Affine2().setRotationAbout(10, 20, Math.toRadians(90));
        assertEquals(10, r.applyX(10, 20), EPS);
        assertEquals(20, r.applyY(10, 20), EPS);
        // a point to the right of the pivot goes above it on screen (smaller y)
        assertEquals(10, r.applyX(15, 20), EPS);
        assertEquals(15, r.applyY(15, 20), EPS);
        assertEquals(Math.toRadians(90), r.rotation(), EPS);
    }

    @Test
    void compositionAppliesInTheNamedOrder() {
        Affine2 rot = new Affine2().setRotationAbout(0, 0, Math.toRadians(90));
        Affine2 move = new Affine2().setTranslation(5, 0);
        Affine2 rotThenMove = rot.copy().preMul(move);
        assertEquals(5, rotThenMove.applyX(1, 0), EPS);
        assertEquals(-1, rotThenMove.applyY(1, 0), EPS);
        Affine2 moveThenRot = rot.copy().mul(move);
        assertEquals(0, moveThenRot.applyX(1, 0), EPS);
        assertEquals(-6, moveThenRot.applyY(1, 0), EPS);
    }

    @Test
    void inverseUndoesTheTransform() {
        Affine2 a = new Affine2().setRotationAbout(3, -7, 1.234).preMul(new Affine2().setTranslation(11, 2));
        Affine2 id = a.copy().mul(a.copy().inv());
        assertEquals(1, id.m00, EPS);
        assertEquals(0, id.m01, EPS);
        assertEquals(0, id.tx, EPS);
        assertEquals(0, id.m10, EPS);
        assertEquals(1, id.m11, EPS);
        assertEquals(0, id.ty, EPS);
    }
}
