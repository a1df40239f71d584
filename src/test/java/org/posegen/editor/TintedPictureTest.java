package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartMapImage;

/** The tinted rest picture brought up to date by rows is the one made afresh, pixel for pixel. */
class TintedPictureTest {
    private static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }

    @Test
    void changedRowsTintedAgainMatchATintFromScratch() {
        BufferedImage pic = TestDocuments.picture();
        int w = pic.getWidth(), h = pic.getHeight();
        int[] argb = pixels(pic);
        short[] labels = new short[w * h];
        for (int i = 0; i < labels.length; i++) {
            labels[i] = (argb[i] >>> 24) == 0 ? PartMap.NONE : (short) ((i % w) / 60 % 3);
        }
        TintedPicture t = new TintedPicture();
        BufferedImage first = t.of(pic, labels);
        int v = t.version();
        assertArrayEquals(pixels(new TintedPicture().of(pic, labels)), pixels(first));
        assertSame(first, t.of(pic, labels), "the same image");
        assertEquals(v, t.version(), "nothing changed: nothing tinted");

        int x = 200, y = 150;
        assertNotEquals(PartMap.NONE, labels[y * w + x], "an opaque pixel");
        int before = first.getRGB(x, y);
        for (int py = y - 5; py <= y + 5; py++) { // a dab's worth of pixels go to part 2
            for (int px = x - 5; px <= x + 5; px++) {
                if (labels[py * w + px] != PartMap.NONE) {
                    labels[py * w + px] = 2;
                }
            }
        }
        labels[y * w + x] = (short) (labels[y * w + x] == 2 ? 1 : 2);
        BufferedImage again = t.of(pic, labels);
        assertSame(first, again, "brought up to date in place");
        assertNotEquals(v, t.version(), "and its version moved");
        assertNotEquals(before, again.getRGB(x, y));
        assertArrayEquals(pixels(new TintedPicture().of(pic, labels)), pixels(again), "as if tinted afresh, the lines included");
        int c = PartMapImage.colour(labels[y * w + x]);
        assertNotEquals(argb[y * w + x], again.getRGB(x, y), "tinted toward " + Integer.toHexString(c));
    }
}
