package org.posegen.picture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Random;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;

class FlatBackgroundTest {
    /** A figure on a light grey background, through a real JPEG encoding (its noise and ringing). */
    static BufferedImage jpegFigure() throws IOException {
        BufferedImage p = new BufferedImage(240, 320, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = p.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(new Color(232, 232, 228));
        g.fillRect(0, 0, 240, 320);
        g.setColor(new Color(40, 60, 150));
        g.fillOval(90, 20, 60, 60); // head
        g.fillRect(95, 80, 50, 120); // body
        g.setColor(new Color(160, 40, 30));
        g.fillRect(60, 140, 120, 40); // a ring: its hole is background not connected to the border
        g.setColor(new Color(232, 232, 228));
        g.fillRect(100, 150, 40, 20);
        g.dispose();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(p, "jpg", out);
        return ImageIO.read(new ByteArrayInputStream(out.toByteArray()));
    }

    @Test
    void aJpegHasNoTransparencyAndAPngWithAClearPixelHas() throws IOException {
        assertFalse(FlatBackground.hasTransparency(jpegFigure()));
        BufferedImage opaque = new BufferedImage(10, 10, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < 10; y++) {
            for (int x = 0; x < 10; x++) {
                opaque.setRGB(x, y, 0xFF102030);
            }
        }
        assertFalse(FlatBackground.hasTransparency(opaque), "an alpha channel that is opaque everywhere");
        opaque.setRGB(3, 4, 0x80102030);
        assertTrue(FlatBackground.hasTransparency(opaque));
    }

    @Test
    void theBackgroundConnectedToTheBorderBecomesTransparentAndTheFigureStays() throws IOException {
        BufferedImage in = jpegFigure();
        FlatBackground.Result r = FlatBackground.remove(in, FlatBackground.DEFAULT_TOLERANCE);
        BufferedImage out = r.picture();
        assertTrue(r.isFlat(), "flat border: " + r.flatBorder());
        assertEquals(0, alpha(out, 5, 5));
        assertEquals(0, alpha(out, 230, 310));
        assertEquals(0, alpha(out, 30, 250));
        assertEquals(255, alpha(out, 120, 50), "the head");
        assertEquals(255, alpha(out, 120, 110), "the body");
        assertEquals(255, alpha(out, 70, 160), "the ring");
        assertEquals(255, alpha(out, 120, 160), "the ring's hole is not connected to the border: kept");
        assertEquals(in.getRGB(120, 110) & 0xFFFFFF, out.getRGB(120, 110) & 0xFFFFFF, "colours unchanged");
        long clear = 0;
        for (int y = 0; y < out.getHeight(); y++) {
            for (int x = 0; x < out.getWidth(); x++) {
                clear += alpha(out, x, y) == 0 ? 1 : 0;
            }
        }
        assertEquals(r.removed(), clear);
        assertTrue(Math.abs(((r.background() >> 16) & 0xFF) - 232) <= 3, Integer.toHexString(r.background()));
        assertFalse(FlatBackground.hasTransparency(in), "the original is untouched");
    }

    @Test
    void aNoisyBorderIsNotFlatAndTheToleranceIsChecked() {
        BufferedImage noise = new BufferedImage(100, 80, BufferedImage.TYPE_INT_RGB);
        Random rnd = new Random(3);
        for (int y = 0; y < 80; y++) {
            for (int x = 0; x < 100; x++) {
                noise.setRGB(x, y, rnd.nextInt(0x1000000));
            }
        }
        assertFalse(FlatBackground.remove(noise, 16).isFlat());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> FlatBackground.remove(noise, 300));
        assertTrue(e.getMessage().contains("between 0 and 255"), e.getMessage());
    }

    private static int alpha(BufferedImage p, int x, int y) {
        return p.getRGB(x, y) >>> 24;
    }
}
