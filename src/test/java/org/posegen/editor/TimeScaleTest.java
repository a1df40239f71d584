package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The ruler's view of time: whole length unzoomed, zoom about a time, scroll, stay in range, readable labels. */
class TimeScaleTest {
    private static final int W = 814; // 800 usable pixels with a margin of 7

    @Test
    void unzoomedTheViewIsTheWholeLengthBetweenTheMargins() {
        TimeScale s = new TimeScale(7);
        s.setLength(10);
        assertEquals(7, s.x(0, W), 1e-9);
        assertEquals(W - 7, s.x(10, W), 1e-9);
        assertEquals(5, s.time(s.x(5, W), W), 1e-9);
        assertFalse(s.zoomed());
    }

    @Test
    void zoomingKeepsTheTimeAroundWhichItZoomsInPlace() {
        TimeScale s = new TimeScale(7);
        s.setLength(10);
        double before = s.x(3, W);
        s.zoom(4, 3);
        assertEquals(2.5, s.span(), 1e-9);
        assertEquals(before, s.x(3, W), 1e-9);
        assertTrue(s.zoomed());
        s.zoom(1e9, 3);
        assertEquals(TimeScale.MIN_SPAN, s.span(), 1e-9, "no closer than the narrowest view");
        s.zoom(1e-9, 3);
        assertEquals(10, s.span(), 1e-9, "no farther than the whole length");
        assertEquals(0, s.start(), 1e-9);
        s.zoom(Double.NaN, 3);
        assertEquals(10, s.span(), 1e-9, "a NaN zoom changes nothing");
    }

    @Test
    void scrollingAndRevealingStayInsideTheLength() {
        TimeScale s = new TimeScale(7);
        s.setLength(60);
        s.zoom(6, 0);
        assertEquals(0, s.start(), 1e-9);
        s.scroll(-5);
        assertEquals(0, s.start(), 1e-9, "not before 0 s");
        s.scroll(1000);
        assertEquals(50, s.start(), 1e-9, "not after the end");
        s.reveal(12);
        assertEquals(12, s.start(), 1e-9, "an earlier time comes into view at the left");
        s.reveal(30);
        assertEquals(20, s.start(), 1e-9, "a later time comes into view at the right");
        s.setLength(15);
        assertEquals(15, s.length(), 1e-9);
        assertTrue(s.start() + s.span() <= 15 + 1e-9, "a shorter length pulls the view back inside it");
        s.reset();
        assertFalse(s.zoomed());
    }

    @Test
    void labelsAreAtLeastTheGapApartAtAnyZoom() {
        TimeScale s = new TimeScale(7);
        for (double len : new double[] {2, 7, 60, 600, 7200}) {
            s.setLength(len);
            s.reset();
            for (int k = 0; k < 12; k++) {
                double step = s.labelStep(W);
                double gap = s.x(step, W) - s.x(0, W);
                assertTrue(gap >= TimeScale.LABEL_GAP || step == 3600, len + " s, span " + s.span() + ": gap " + gap);
                s.zoom(2, 0);
            }
        }
    }
}
