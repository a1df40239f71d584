package org.posegen.parts;

/**
 * A picture as the cells the part map works on: one pixel each, or a square block of pixels for a
 * picture above {@link PartMapper#MAX_CELLS} pixels; per cell an opaque flag (mean alpha at least
 * half the picture's largest) and the alpha-weighted mean colour (0xRRGGBB). Cells are indexed row by
 * row over the grid padded by one transparent cell on every side ({@link #index}), so a neighbour
 * step never leaves the arrays. Immutable after construction; built on the calling thread.
 */
final class PartGrid {
    /** Pixels per cell side. */
    final int factor;
    /** Cells across and down (without the padding). */
    final int width, height;
    /** Cells per padded row. */
    final int stride;
    /** The alpha from which a pixel counts as opaque (half the picture's largest). */
    final int threshold;
    final boolean[] opaque;
    final int[] colour;

    PartGrid(int[] argb, int pw, int ph) {
        long pixels = (long) pw * ph;
        factor = (int) Math.max(1, Math.ceil(Math.sqrt((double) pixels / PartMapper.MAX_CELLS)));
        width = (pw + factor - 1) / factor;
        height = (ph + factor - 1) / factor;
        stride = width + 2;
        opaque = new boolean[stride * (height + 2)];
        colour = new int[opaque.length];
        int max = 0;
        for (int c : argb) {
            max = Math.max(max, c >>> 24);
        }
        threshold = Math.max(1, (max + 1) / 2);
        int f = factor;
        for (int cy = 0; cy < height; cy++) {
            int y0 = cy * f, y1 = Math.min(ph, y0 + f);
            for (int cx = 0; cx < width; cx++) {
                int x0 = cx * f, x1 = Math.min(pw, x0 + f);
                long a = 0, r = 0, gg = 0, b = 0;
                for (int y = y0; y < y1; y++) {
                    for (int x = x0; x < x1; x++) {
                        int c = argb[y * pw + x];
                        int al = c >>> 24;
                        a += al;
                        r += (long) al * ((c >> 16) & 0xFF);
                        gg += (long) al * ((c >> 8) & 0xFF);
                        b += (long) al * (c & 0xFF);
                    }
                }
                int i = index(cx, cy);
                int n = (y1 - y0) * (x1 - x0);
                opaque[i] = a >= (long) threshold * n;
                if (a > 0) {
                    colour[i] = (int) (r / a) << 16 | (int) (gg / a) << 8 | (int) (b / a);
                }
            }
        }
    }

    int index(int cx, int cy) {
        return (cy + 1) * stride + cx + 1;
    }

    /**
     * Per cell the largest colour step (0..1 less the free threshold) between it and the cells up
     * to two steps away, a transparent one counting as a full step: high across a drawn line,
     * along it and along the silhouette, so a part neither crosses an outline nor travels along
     * one (or along the rim of the picture) cheaply.
     */
    float[] edges() {
        // the largest channel difference to any cell of the 5 x 5 window is, per channel, the larger
        // of (window max - own) and (own - window min): window maxima (separable, 2 cells each way)
        // of each channel, of 255 minus it (for the minimum) and of a transparent-or-outside flag
        int r = 2, ew = width + 2 * r, eh = height + 2 * r, n = ew * eh;
        int[][] m = new int[7][n]; // 0..2: channel, 3..5: 255 - channel, 6: transparent or outside
        for (int y = 0; y < eh; y++) {
            for (int x = 0; x < ew; x++) {
                int cx = x - r, cy = y - r, e = y * ew + x;
                boolean in = cx >= 0 && cy >= 0 && cx < width && cy < height && opaque[index(cx, cy)];
                int c = in ? colour[index(cx, cy)] : 0;
                for (int ch = 0; ch < 3; ch++) {
                    int v = (c >> (16 - 8 * ch)) & 0xFF;
                    m[ch][e] = in ? v : 0;
                    m[3 + ch][e] = in ? 255 - v : 0;
                }
                m[6][e] = in ? 0 : 1;
            }
        }
        int[] tmp = new int[n];
        for (int[] a : m) {
            windowMax(a, tmp, ew, eh, r);
        }
        float[] e = new float[opaque.length];
        for (int cy = 0; cy < height; cy++) {
            for (int cx = 0; cx < width; cx++) {
                int i = index(cx, cy);
                if (!opaque[i]) {
                    continue;
                }
                int w = (cy + r) * ew + cx + r;
                if (m[6][w] > 0) {
                    e[i] = 1;
                    continue;
                }
                int c = colour[i], d = 0;
                for (int ch = 0; ch < 3; ch++) {
                    int v = (c >> (16 - 8 * ch)) & 0xFF;
                    d = Math.max(d, Math.max(m[ch][w] - v, v - (255 - m[3 + ch][w])));
                }
                float f = d / 255f;
                e[i] = f <= PartMapper.EDGE_THRESHOLD ? 0 : (f - PartMapper.EDGE_THRESHOLD) / (1 - PartMapper.EDGE_THRESHOLD);
            }
        }
        return e;
    }

    /** Replaces {@code a} (ew x eh, row by row) by its maximum over the (2r + 1)-square window clipped to the array. */
    private static void windowMax(int[] a, int[] tmp, int ew, int eh, int r) {
        for (int y = 0; y < eh; y++) { // along the rows into tmp
            int o = y * ew;
            for (int x = 0; x < ew; x++) {
                int v = 0;
                for (int j = Math.max(0, x - r), to = Math.min(ew - 1, x + r); j <= to; j++) {
                    v = Math.max(v, a[o + j]);
                }
                tmp[o + x] = v;
            }
        }
        for (int y = 0; y < eh; y++) { // down the columns back into a, a row at a time
            int o = y * ew, from = Math.max(0, y - r), to = Math.min(eh - 1, y + r);
            System.arraycopy(tmp, from * ew, a, o, ew);
            for (int yy = from + 1; yy <= to; yy++) {
                int q = yy * ew;
                for (int x = 0; x < ew; x++) {
                    a[o + x] = Math.max(a[o + x], tmp[q + x]);
                }
            }
        }
    }
}
