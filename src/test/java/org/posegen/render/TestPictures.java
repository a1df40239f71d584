package org.posegen.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.GradientPaint;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;

import static org.junit.jupiter.api.Assertions.fail;

/** Pictures the render tests draw themselves with Java2D, and pixel comparison helpers. */
final class TestPictures {
    private TestPictures() {
    }

    /**
     * A "character": anti-aliased, gradient-filled shapes with soft edges and a half-transparent
     * part, on a transparent background with a transparent margin (so an alpha mask trims).
     */
    static BufferedImage character(int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = antialiased(img);
        g.setPaint(new GradientPaint(0, 0, new Color(220, 60, 40), w, h, new Color(40, 90, 230)));
        g.fill(new Ellipse2D.Double(w * 0.30, h * 0.12, w * 0.40, h * 0.76)); // body
        g.setPaint(new GradientPaint(0, 0, new Color(250, 210, 60), 0, h, new Color(30, 160, 70)));
        g.fill(new RoundRectangle2D.Double(w * 0.08, h * 0.40, w * 0.84, h * 0.16, 12, 12)); // arms
        g.setColor(new Color(255, 255, 255, 140));
        g.fill(new Ellipse2D.Double(w * 0.42, h * 0.20, w * 0.16, h * 0.18)); // translucent face
        g.setColor(new Color(20, 20, 20));
        g.setStroke(new BasicStroke(2.5f));
        g.draw(new Ellipse2D.Double(w * 0.30, h * 0.12, w * 0.40, h * 0.76)); // outline
        g.dispose();
        return img;
    }

    /** Opaque, and different at every pixel: red rises with x, green with y, blue stripes. */
    static BufferedImage gradient(int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int r = x * 255 / Math.max(1, w - 1);
                int g = y * 255 / Math.max(1, h - 1);
                int b = ((x / 7 + y / 5) % 2) * 200 + 30;
                img.setRGB(x, y, 0xFF000000 | r << 16 | g << 8 | b);
            }
        }
        return img;
    }

    /** One colour everywhere. */
    static BufferedImage flat(int w, int h, int argb) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                img.setRGB(x, y, argb);
            }
        }
        return img;
    }

    /** Four flat quadrants: red top-left, green top-right, blue bottom-left, transparent bottom-right. */
    static BufferedImage quadrants(int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                boolean left = x < w / 2;
                boolean top = y < h / 2;
                int c = top ? (left ? 0xFFFF0000 : 0xFF00FF00) : (left ? 0xFF0000FF : 0x00000000);
                img.setRGB(x, y, c);
            }
        }
        return img;
    }

    /** White anti-aliased shapes on transparent: a disc, a thin ring, a thin diagonal line. */
    static BufferedImage whiteShapes(int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = antialiased(img);
        g.setColor(Color.WHITE);
        g.fill(new Ellipse2D.Double(w * 0.1, h * 0.15, w * 0.45, h * 0.6));
        g.setStroke(new BasicStroke(1.3f));
        g.draw(new Ellipse2D.Double(w * 0.6, h * 0.2, w * 0.3, h * 0.5));
        g.drawLine((int) (w * 0.1), (int) (h * 0.9), (int) (w * 0.9), (int) (h * 0.8));
        g.dispose();
        return img;
    }

    /** The picture's alpha channel, row by row, as CanvasBuilder wants it. */
    static byte[] alphaMask(BufferedImage img) {
        byte[] mask = new byte[img.getWidth() * img.getHeight()];
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                mask[y * img.getWidth() + x] = (byte) (img.getRGB(x, y) >>> 24);
            }
        }
        return mask;
    }

    static int a(int argb) {
        return argb >>> 24;
    }

    static int r(int argb) {
        return (argb >> 16) & 0xFF;
    }

    static int g(int argb) {
        return (argb >> 8) & 0xFF;
    }

    static int b(int argb) {
        return argb & 0xFF;
    }

    static String hex(int argb) {
        return String.format("%08X", argb);
    }

    /** Largest channel difference between two ARGB colours (alpha included). */
    static int maxDiff(int p, int q) {
        return Math.max(Math.max(Math.abs(a(p) - a(q)), Math.abs(r(p) - r(q))),
                Math.max(Math.abs(g(p) - g(q)), Math.abs(b(p) - b(q))));
    }

    static void assertColor(int expected, int actual, int tolerance, String where) {
        if (maxDiff(expected, actual) > tolerance) {
            fail(where + ": expected " + hex(expected) + " (+-" + tolerance + "), got " + hex(actual));
        }
    }

    /** Asserts both images have the same size and every pixel matches exactly. */
    static void assertSameImage(BufferedImage expected, BufferedImage actual, String what) {
        if (expected.getWidth() != actual.getWidth() || expected.getHeight() != actual.getHeight()) {
            fail(what + ": size " + actual.getWidth() + "x" + actual.getHeight() + ", expected "
                    + expected.getWidth() + "x" + expected.getHeight());
        }
        int differing = 0;
        String first = null;
        for (int y = 0; y < expected.getHeight(); y++) {
            for (int x = 0; x < expected.getWidth(); x++) {
                int e = expected.getRGB(x, y);
                int a = actual.getRGB(x, y);
                if (e != a) {
                    if (differing++ == 0) {
                        first = "(" + x + "," + y + ") " + hex(a) + " instead of " + hex(e);
                    }
                }
            }
        }
        if (differing > 0) {
            fail(what + ": " + differing + " pixels differ, first " + first);
        }
    }

    private static Graphics2D antialiased(BufferedImage img) {
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setRenderingHint(RenderingHints.KEY_RENDERING, RenderingHints.VALUE_RENDER_QUALITY);
        return g;
    }
}
