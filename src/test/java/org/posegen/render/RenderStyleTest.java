package org.posegen.render;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class RenderStyleTest {
    @Test
    void defaultsShowThePictureOnlyOnTransparent() {
        RenderStyle s = new RenderStyle();
        assertTrue(s.showPicture());
        assertFalse(s.showWireframe());
        assertFalse(s.showBones());
        assertNull(s.boneSegments());
        assertNull(s.controlPoints());
        assertNull(s.vertexColors());
        assertEquals(-1, s.selectedBone());
        assertEquals(0, s.background());
        assertEquals(1f, s.pictureOpacity());
    }

    @Test
    void settersChainAndCopySharesArrays() {
        float[] bones = {0, 0, 10, 10};
        RenderStyle s = new RenderStyle().showBones(true).boneSegments(bones).selectedBone(0)
                .showWireframe(true).wireframeColor(0x11223344).background(0xFF000000);
        RenderStyle c = s.copy();
        assertSame(bones, c.boneSegments());
        assertTrue(c.showBones());
        assertTrue(c.showWireframe());
        assertEquals(0, c.selectedBone());
        assertEquals(0x11223344, c.wireframeColor());
        assertEquals(0xFF000000, c.background());
        c.showBones(false);
        assertTrue(s.showBones(), "copy is independent");
    }

    @Test
    void brushCircleIsSetClearedAndCopied() {
        RenderStyle s = new RenderStyle();
        assertFalse(s.hasBrushCircle());
        s.brushCircle(10, 20, 5, 0xFFFFFFFF);
        RenderStyle c = s.copy();
        assertTrue(c.hasBrushCircle());
        assertEquals(10f, c.brushCircleX());
        assertEquals(20f, c.brushCircleY());
        assertEquals(5f, c.brushCircleRadius());
        assertEquals(0xFFFFFFFF, c.brushCircleColor());
        s.noBrushCircle();
        assertFalse(s.hasBrushCircle());
        assertTrue(c.hasBrushCircle(), "copy is independent");
        assertThrows(IllegalArgumentException.class, () -> s.brushCircle(0, 0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> s.brushCircle(Float.NaN, 0, 1, 0));
    }

    @Test
    void rejectsMalformedArraysAndRanges() {
        RenderStyle s = new RenderStyle();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> s.boneSegments(new float[6]));
        assertTrue(e.getMessage().contains("6 floats"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> s.controlPoints(new float[3]));
        assertThrows(IllegalArgumentException.class, () -> s.vertexColors(new float[5]));
        assertThrows(IllegalArgumentException.class, () -> s.selectedBone(-2));
        assertThrows(IllegalArgumentException.class, () -> s.pictureOpacity(1.5f));
        assertThrows(IllegalArgumentException.class, () -> s.boneFillAlpha(Float.NaN));
        assertThrows(IllegalArgumentException.class, () -> s.controlPointSizePx(0));
        s.boneSegments(null).controlPoints(null).vertexColors(null); // null clears
        assertNull(s.boneSegments());
    }
}
