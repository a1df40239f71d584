package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The grid max-flow against cuts whose cost is known. */
class GridMinCutTest {
    /** A w x h grid, source on the left column, sink on the right, every step of capacity 1 except those crossing from column {@code cheap} to the next. */
    private static GridMinCut strip(int w, int h, int cheap, float cheapCost) {
        GridMinCut cut = new GridMinCut(w, h);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                cut.include(x, y);
            }
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                for (int k = 0; k < 8; k += 2) {
                    int xq = x + GridMinCut.DX[k], yq = y + GridMinCut.DY[k];
                    if (cut.included(xq, yq)) {
                        boolean crosses = Math.min(x, xq) == cheap && Math.max(x, xq) == cheap + 1;
                        cut.capacity(x, y, k, crosses ? cheapCost : 1);
                    }
                }
            }
            cut.fix(0, y, true);
            cut.fix(w - 1, y, false);
        }
        return cut;
    }

    @Test
    void theFlowIsTheCheapestColumnOfSteps() {
        int w = 30, h = 12;
        GridMinCut cut = strip(w, h, 17, 0.05f);
        // between columns 17 and 18: h straight steps and 2 (h - 1) diagonal ones
        double expected = 0.05 * (h + 2 * (h - 1));
        assertEquals(expected, cut.solve(), 1e-4);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                assertEquals(x <= 17, cut.sourceSide(x, y), "cell " + x + ", " + y);
            }
        }
    }

    @Test
    void withoutACheapColumnTheCutIsStillOneColumnOfSteps() {
        int w = 9, h = 7;
        GridMinCut cut = strip(w, h, -5, 1);
        assertEquals(h + 2 * (h - 1), cut.solve(), 1e-4);
        int source = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                source += cut.sourceSide(x, y) ? 1 : 0;
            }
        }
        assertTrue(source >= h && source <= (w - 1) * h && source % h == 0, "whole columns on the source's side: " + source);
    }
}
