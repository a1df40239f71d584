package org.posegen.picking;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class PickerTest {
    /** Bone 0 from (100,100) to (200,100); bone 1 from (200,100) to (200,200); bone 2 crosses bone 0. */
    private static final float[] SEGMENTS = {100, 100, 200, 100, 200, 100, 200, 200, 150, 60, 150, 140};
    private final Picker picker = new Picker(4, 10);
    private final Camera camera = new Camera();
    private final Ray ray = new Ray();
    private final Picker.Hit hit = new Picker.Hit();

    PickerTest() {
        camera.setViewport(400, 300);
        camera.set(0, 0, 1);
    }

    private Picker.Hit at(double x, double y, float[] points, int selected) {
        camera.ray(camera.toScreenX(x), camera.toScreenY(y), ray);
        return picker.pick(ray, camera.unitsPerPixel(), points, SEGMENTS, selected, hit);
    }

    @Test
    void boneMiddleIsABoneHit() {
        Picker.Hit h = at(130, 101, null, -1);
        assertEquals(Picker.Kind.BONE, h.kind);
        assertEquals(0, h.index);
        assertEquals(130, h.x, 1e-6);
        assertEquals(101, h.y, 1e-6);
    }

    @Test
    void emptySpaceIsNoHit() {
        assertTrue(at(300, 250, new float[]{100, 100}, -1).isNone());
        assertTrue(at(130, 125, null, -1).isNone(), "beside the bone, outside its kite");
    }

    @Test
    void controlPointsHavePriorityOverBones() {
        float[] points = {100, 100, 200, 100, 200, 200, 130, 100};
        Picker.Hit h = at(131, 102, points, -1);
        assertEquals(Picker.Kind.CONTROL_POINT, h.kind);
        assertEquals(3, h.index);
    }

    @Test
    void controlPointSizeIsInScreenPixels() {
        float[] points = {100, 100};
        assertEquals(Picker.Kind.CONTROL_POINT, at(104, 104, points, -1).kind);
        camera.set(0, 0, 4); // zoomed in: 4 screen px per picture px, the square is 2.5 picture px
        assertEquals(Picker.Kind.BONE, at(104, 100.5, points, -1).kind, "outside the square, on bone 0");
        assertEquals(Picker.Kind.CONTROL_POINT, at(101, 101, points, -1).kind);
    }

    @Test
    void whereBonesOverlapTheOneDrawnOnTopWins() {
        // (150, 100) lies on bone 0 and bone 2; bone 2 is drawn later, so it is nearer the viewer.
        Picker.Hit h = at(150, 100, null, -1);
        assertEquals(2, h.index);
        // The selected bone is drawn last, on top.
        assertEquals(0, at(150, 100, null, 0).index);
    }

    @Test
    void nearestOfSeveralControlPointsWins() {
        float[] points = {150, 150, 152, 150};
        // Both squares contain (151, 150); the later one is drawn on top.
        assertEquals(1, at(151, 150, points, -1).index);
    }

    @Test
    void thinBonesGetTheMinimumWidth() {
        float[] seg = {0, 0, 20, 0}; // 20 px long: 9 % of that is 1.8 px, the minimum is 4 px
        camera.ray(camera.toScreenX(3), camera.toScreenY(2.5), ray);
        assertEquals(Picker.Kind.BONE, picker.pick(ray, 1, null, seg, -1, hit).kind);
        camera.ray(camera.toScreenX(3), camera.toScreenY(5), ray);
        assertTrue(picker.pick(ray, 1, null, seg, -1, hit).isNone());
    }
}
