package org.posegen.picture;

import java.awt.image.BufferedImage;

/**
 * A picture's flat background made transparent: the background colour is the commonest colour
 * of the picture's border, and every pixel connected to the border (4-connected) whose colour is
 * within a tolerance of it becomes transparent; pixels next to those that are only a little
 * farther from it become partly transparent (a soft edge instead of a halo). For pictures without
 * an alpha channel (a JPEG), whose character the skeleton fit cannot otherwise tell from the
 * background. Stateless; works on any thread; colours are 8-bit channels, the tolerance is the
 * largest difference of any channel (0..255).
 */
public final class FlatBackground {
    /** The tolerance a user starts from. */
    public static final int DEFAULT_TOLERANCE = 32;
    /** Below this fraction of the border within the tolerance of its commonest colour, the background is not flat. */
    public static final double FLAT_BORDER = 0.6;

    private FlatBackground() {
    }

    /**
     * The picture with its background removed.
     *
     * @param picture    the new picture (ARGB, the original untouched)
     * @param removed    pixels made fully transparent
     * @param background the background colour ({@code 0xRRGGBB})
     * @param flatBorder the fraction of the border pixels within the tolerance of that colour
     */
    public record Result(BufferedImage picture, long removed, int background, double flatBorder) {
        /** Whether the border is mostly one colour (else removing it takes little away, or the wrong thing). */
        public boolean isFlat() {
            return flatBorder >= FLAT_BORDER;
        }
    }

    /** Whether any pixel of the picture is less than fully opaque. */
    public static boolean hasTransparency(BufferedImage picture) {
        if (!picture.getColorModel().hasAlpha()) {
            return false;
        }
        int w = picture.getWidth();
        int[] row = new int[w];
        for (int y = 0; y < picture.getHeight(); y++) {
            picture.getRGB(0, y, w, 1, row, 0, w);
            for (int p : row) {
                if (p >>> 24 != 0xFF) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Removes the background within {@code tolerance}.
     *
     * @throws IllegalArgumentException for a tolerance outside 0..255
     */
    public static Result remove(BufferedImage picture, int tolerance) {
        if (tolerance < 0 || tolerance > 255) {
            throw new IllegalArgumentException("the tolerance must be between 0 and 255, got " + tolerance);
        }
        int w = picture.getWidth(), h = picture.getHeight();
        int[] px = picture.getRGB(0, 0, w, h, null, 0, w);
        int bg = borderColour(px, w, h);
        long border = 0, near = 0;
        byte[] state = new byte[w * h]; // 0 unvisited, 1 removed, 2 kept
        int[] queue = new int[w * h];
        int head = 0, tail = 0;
        for (int i = 0; i < px.length; i++) {
            int x = i % w, y = i / w;
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) {
                border++;
                if (distance(px[i], bg) <= tolerance) {
                    near++;
                    if (state[i] == 0) {
                        state[i] = 1;
                        queue[tail++] = i;
                    }
                }
            }
        }
        while (head < tail) {
            int i = queue[head++], x = i % w, y = i / w;
            for (int k = 0; k < 4; k++) {
                int xx = x + (k == 0 ? 1 : k == 1 ? -1 : 0), yy = y + (k == 2 ? 1 : k == 3 ? -1 : 0);
                if (xx < 0 || yy < 0 || xx >= w || yy >= h) {
                    continue;
                }
                int j = yy * w + xx;
                if (state[j] == 0 && distance(px[j], bg) <= tolerance) {
                    state[j] = 1;
                    queue[tail++] = j;
                }
            }
        }
        int[] out = new int[px.length];
        for (int i = 0; i < px.length; i++) {
            if (state[i] == 1) {
                out[i] = px[i] & 0x00FFFFFF;
                continue;
            }
            int alpha = px[i] >>> 24;
            if (touchesRemoved(state, w, h, i)) { // the edge: as transparent as it is near the background
                double f = Math.min(1, (distance(px[i], bg) - tolerance) / (double) Math.max(1, tolerance));
                alpha = (int) Math.round(alpha * Math.max(0, f));
            }
            out[i] = alpha << 24 | px[i] & 0x00FFFFFF;
        }
        BufferedImage r = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        r.setRGB(0, 0, w, h, out, 0, w);
        return new Result(r, tail, bg & 0xFFFFFF, border == 0 ? 0 : (double) near / border);
    }

    private static boolean touchesRemoved(byte[] state, int w, int h, int i) {
        int x = i % w, y = i / w;
        return x > 0 && state[i - 1] == 1 || x < w - 1 && state[i + 1] == 1
                || y > 0 && state[i - w] == 1 || y < h - 1 && state[i + w] == 1;
    }

    /** The commonest colour of the border pixels (colours binned by their top 5 bits per channel, then averaged within the bin). */
    private static int borderColour(int[] px, int w, int h) {
        int[] count = new int[1 << 15];
        long[] sum = new long[3 << 15];
        for (int i = 0; i < px.length; i++) {
            int x = i % w, y = i / w;
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) {
                int p = px[i], r = p >> 16 & 0xFF, g = p >> 8 & 0xFF, b = p & 0xFF;
                int bin = (r >> 3) << 10 | (g >> 3) << 5 | b >> 3;
                count[bin]++;
                sum[3 * bin] += r;
                sum[3 * bin + 1] += g;
                sum[3 * bin + 2] += b;
            }
        }
        int best = 0;
        for (int b = 1; b < count.length; b++) {
            if (count[b] > count[best]) {
                best = b;
            }
        }
        int n = Math.max(1, count[best]);
        return 0xFF000000 | (int) (sum[3 * best] / n) << 16 | (int) (sum[3 * best + 1] / n) << 8 | (int) (sum[3 * best + 2] / n);
    }

    /** The largest difference of the red, green and blue channels. */
    private static int distance(int a, int b) {
        return Math.max(Math.abs((a >> 16 & 0xFF) - (b >> 16 & 0xFF)),
                Math.max(Math.abs((a >> 8 & 0xFF) - (b >> 8 & 0xFF)), Math.abs((a & 0xFF) - (b & 0xFF))));
    }
}
