package org.posegen.skeleton.fit;

import java.awt.image.BufferedImage;

/**
 * The drawing seen from the working grid: its colours ({@link #colour}) and, mostly, the lines it
 * is outlined with: how much of the picture around
 * a cell-space point is dark ink (opaque and darker than {@link #DARK}), 0..1. Clip art draws every
 * part with dark strokes, so an arm lying over the body, which the alpha does not show, still has
 * its two sides drawn ({@link ArmOverBody}). The dark map is made on first use only (from the
 * picture block-averaged like the alpha, at most about a megapixel) and shared with the mirrored
 * view. Cell coordinates of one {@link WorkMask} (the mirrored view reads cell x as w - x); not
 * thread-safe (one per fit).
 */
final class Ink {
    /** A pixel is ink when it is at least half opaque and its luma is below this (0..255). */
    static final int DARK = 90;

    private final BufferedImage picture;
    private final WorkMask m;
    private final boolean mirror;
    private final Ink source;
    private float[] dark;
    private int k, aw, ah;

    private Ink(BufferedImage picture, WorkMask m, boolean mirror, Ink source) {
        this.picture = picture;
        this.m = m;
        this.mirror = mirror;
        this.source = source;
    }

    /** The ink of {@code picture} seen on the grid of {@code m}, made on first use. */
    static Ink of(BufferedImage picture, WorkMask m) {
        return new Ink(picture, m, false, null);
    }

    /** The same ink seen on the mirrored grid ({@link WorkMask#mirrored()}). */
    Ink mirrored() {
        return new Ink(picture, m, !mirror, this);
    }

    /** The ink fraction at a cell-space point, interpolated between analysis pixels (0 outside the picture). */
    double at(double cx, double cy) {
        Ink s = source == null ? this : source;
        s.make();
        double x = mirror ? m.w - cx : cx;
        double px = (m.pictureX(x)) / s.k - 0.5, py = (m.pictureY(cy)) / s.k - 0.5;
        int x0 = (int) Math.floor(px), y0 = (int) Math.floor(py);
        double tx = px - x0, ty = py - y0;
        return (1 - ty) * ((1 - tx) * s.pixel(x0, y0) + tx * s.pixel(x0 + 1, y0))
                + ty * ((1 - tx) * s.pixel(x0, y0 + 1) + tx * s.pixel(x0 + 1, y0 + 1));
    }

    /** The picture's colour (0xRRGGBB) at a cell-space point, the nearest pixel's; -1 outside the picture or where it is less than half opaque. */
    int colour(double cx, double cy) {
        double x = mirror ? m.w - cx : cx;
        int px = (int) Math.floor(m.pictureX(x)), py = (int) Math.floor(m.pictureY(cy));
        if (px < 0 || py < 0 || px >= picture.getWidth() || py >= picture.getHeight()) {
            return -1;
        }
        int c = picture.getRGB(px, py);
        return (c >>> 24) < 128 ? -1 : c & 0xFFFFFF;
    }

    private double pixel(int x, int y) {
        return x < 0 || y < 0 || x >= aw || y >= ah ? 0 : dark[y * aw + x];
    }

    private void make() {
        if (dark != null) {
            return;
        }
        int pw = picture.getWidth(), ph = picture.getHeight();
        k = (int) Math.max(1, Math.ceil(Math.sqrt((double) pw * ph / WorkMask.ANALYSIS_PIXELS)));
        aw = (pw + k - 1) / k;
        ah = (ph + k - 1) / k;
        float[] sum = new float[aw * ah];
        int[] row = new int[pw];
        for (int y = 0; y < ph; y++) {
            picture.getRGB(0, y, pw, 1, row, 0, pw);
            int base = (y / k) * aw;
            for (int x = 0; x < pw; x++) {
                int c = row[x];
                if ((c >>> 24) >= 128 && luma(c) < DARK) {
                    sum[base + x / k]++;
                }
            }
        }
        float norm = 1f / (k * k);
        for (int i = 0; i < sum.length; i++) {
            sum[i] *= norm;
        }
        dark = sum;
    }

    private static int luma(int argb) {
        return (299 * ((argb >> 16) & 255) + 587 * ((argb >> 8) & 255) + 114 * (argb & 255)) / 1000;
    }
}
