package org.posegen.skeleton;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class BoneKiteTest {
    private static final float EPS = 1e-4f;

    @Test
    void kiteIsWidestNearTheStart() {
        float[] k = new float[8];
        assertTrue(BoneKite.kite(10, 20, 110, 20, 0, k));
        assertArrayEquals(new float[] {10, 20, 25, 29, 110, 20, 25, 11}, k, EPS);
        // the wings sit at 15 % of the length, 9 % off the axis, on both sides
        float along = k[2] - 10;
        assertEquals(BoneKite.WIDE_AT * 100, along, EPS);
        assertTrue(along < 50, "wide part nearer the start than the end");
    }

    @Test
    void kiteFollowsTheBoneDirection() {
        float[] k = new float[8];
        assertTrue(BoneKite.kite(0, 0, 0, -50, 0, k)); // pointing up (y down)
        assertArrayEquals(new float[] {0, 0, 4.5f, -7.5f, 0, -50, -4.5f, -7.5f}, k, EPS);
        // wings are symmetric about the axis and perpendicular to it
        assertTrue(BoneKite.kite(3, 4, 33, 44, 0, k));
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
        assertTrue(BoneKite.kite(0, 0, 10, 0, 3, k));
        assertEquals(3, k[3], EPS);
        assertEquals(-3, k[7], EPS);
    }

    @Test
    void zeroLengthBoneHasNoKite() {
        float[] k = {7, 7, 7, 7, 7, 7, 7, 7};
        assertFalse(BoneKite.kite(5, 5, 5, 5, 2, k));
        assertArrayEquals(new float[] {7, 7, 7, 7, 7, 7, 7, 7}, k, "untouched");
    }
}
