package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;

import org.junit.jupiter.api.Test;

class DarkLinesTest {
    private static int grey(int g) {
        return g << 16 | g << 8 | g;
    }

    @Test
    void aThinDarkStrokeIsALineAndTheEdgesOfWideAreasAreNot() {
        int w = 60, h = 40;
        int[] rgb = new int[w * h];
        boolean[] seen = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                // white, a 3 px black stroke at x 10..12, then a red area from x 30 beside a cream one
                int c = x >= 10 && x <= 12 ? 0x101010 : x < 30 ? 0xFFFFFF : (y < 20 ? 0xC43E3A : 0xFAECC8);
                rgb[y * w + x] = c;
                seen[y * w + x] = true;
            }
        }
        boolean[] line = DarkLines.of(rgb, seen, w, h, 3);
        for (int y = 0; y < h; y++) {
            assertTrue(line[y * w + 11], "the stroke at row " + y);
            assertFalse(line[y * w + 9] || line[y * w + 13], "beside the stroke at row " + y);
            for (int x = 30; x < w; x++) {
                assertFalse(line[y * w + x], "the red and cream areas at " + x + "," + y);
            }
        }
    }

    @Test
    void theClosingIsTheLargestThenTheSmallestWithinTheRadius() {
        int w = 37, h = 23, r = 2;
        Random random = new Random(3);
        int[] rgb = new int[w * h];
        boolean[] seen = new boolean[w * h];
        for (int i = 0; i < rgb.length; i++) {
            rgb[i] = grey(random.nextInt(256));
            seen[i] = random.nextInt(8) > 0;
        }
        boolean[] expected = new boolean[w * h];
        int[] dilated = new int[w * h];
        for (int pass = 0; pass < 2; pass++) {
            int[] from = pass == 0 ? null : dilated.clone();
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int e = pass == 0 ? 0 : 255;
                    for (int yy = Math.max(0, y - r); yy <= Math.min(h - 1, y + r); yy++) {
                        for (int xx = Math.max(0, x - r); xx <= Math.min(w - 1, x + r); xx++) {
                            int j = yy * w + xx;
                            e = pass == 0 ? Math.max(e, seen[j] ? rgb[j] & 0xFF : 0) : Math.min(e, seen[j] ? from[j] : 255);
                        }
                    }
                    if (pass == 0) {
                        dilated[y * w + x] = e;
                    } else {
                        expected[y * w + x] = seen[y * w + x] && e - (rgb[y * w + x] & 0xFF) >= DarkLines.DEPTH;
                    }
                }
            }
        }
        assertArrayEquals(expected, DarkLines.of(rgb, seen, w, h, r));
    }
}
