package org.posegen.skeleton.fit;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.awt.image.SinglePixelPackedSampleModel;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The character's silhouette on a small working grid: the picture's alpha is averaged into blocks
 * (to at most about a megapixel), the largest opaque component is found there, and its box is
 * resampled by exact area coverage (pieces a pictogram draws apart by a thin gap joined first:
 * {@link HangingPieces}) so that its longer side spans {@link #SIDE} cells, whatever the
 * picture's size. A cell is inside when at least half of it is opaque (alpha averaged).
 * The fit therefore costs the same on any picture size and gives the same joints, scaled, on a
 * picture drawn at twice the size.
 */
final class WorkMask {
    /** Cells along the longer side of the character's box. */
    static final int SIDE = 240;
    /** Empty cells kept around the character. */
    static final int MARGIN = 4;
    /** Largest pixel count of the block-averaged analysis grid. */
    static final long ANALYSIS_PIXELS = 1_000_000;
    /** A second component at least this fraction of the largest's area is another character. */
    static final double SECOND_CHARACTER = 0.25;
    /**
     * Below this share of the character's cells lying inside it (all eight neighbours in too), the
     * silhouette is all edge: noise, or lines thinner than about three cells, not a character's body.
     */
    static final double MIN_SOLID = 0.05;

    final int w, h;
    final boolean[] in;
    /**
     * The picture's opaque fraction of each cell, 0..1: at least 0.5 where {@link #in} is true,
     * except on a neck drawn in to join a pictogram's floating head, which the picture leaves empty.
     */
    final float[] coverage;
    /** Picture pixels per cell, and the picture position of the grid's top-left corner. */
    final double scale, originX, originY;
    /** What was noticed and ignored (small specks), for the report. */
    final List<String> notes;

    private WorkMask(int w, int h, boolean[] in, float[] coverage, double scale, double originX, double originY, List<String> notes) {
        this.w = w;
        this.h = h;
        this.in = in;
        this.coverage = coverage;
        this.scale = scale;
        this.originX = originX;
        this.originY = originY;
        this.notes = notes;
    }

    /** The same mask mirrored left-right (the picture mapping is kept: cell x becomes w - x). */
    WorkMask mirrored() {
        boolean[] f = new boolean[in.length];
        float[] c = new float[in.length];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                f[y * w + x] = in[y * w + w - 1 - x];
                c[y * w + x] = coverage[y * w + w - 1 - x];
            }
        }
        return new WorkMask(w, h, f, c, scale, originX, originY, notes);
    }

    /** The same mask with the given cells made background (coverage 0): a cut the picture does not show. */
    WorkMask cut(boolean[] removed) {
        boolean[] f = in.clone();
        float[] c = coverage.clone();
        for (int i = 0; i < f.length; i++) {
            if (removed[i]) {
                f[i] = false;
                c[i] = 0;
            }
        }
        return new WorkMask(w, h, f, c, scale, originX, originY, notes);
    }

    /** Picture x of a cell-space x (cell centres at i + 0.5). */
    double pictureX(double cellX) {
        return originX + cellX * scale;
    }

    double pictureY(double cellY) {
        return originY + cellY * scale;
    }

    /** @throws FitException for no opaque pixels or several characters */
    static WorkMask of(BufferedImage picture) {
        int pw = picture.getWidth(), ph = picture.getHeight();
        int k = (int) Math.max(1, Math.ceil(Math.sqrt((double) pw * ph / ANALYSIS_PIXELS)));
        int aw = (pw + k - 1) / k, ah = (ph + k - 1) / k;
        float[] cov = blockCoverage(picture, k, aw, ah);
        boolean any = false;
        for (float v : cov) {
            any |= v > 0;
        }
        Components c = halfCovered(cov, aw, ah);
        if (c.count() == 0) {
            throw new FitException(any ? "no part of the picture is at least half opaque: there is no character to fit"
                    : "the picture has no opaque pixels: there is no character to fit", false);
        }
        List<String> notes = new ArrayList<>();
        float[] drawn = cov; // the picture's own coverage, without a drawn-in neck or joined pieces
        float[] joined = cov.clone();
        int pieces = HangingPieces.join(joined, aw, ah);
        if (pieces > 0) {
            cov = joined;
            c = halfCovered(cov, aw, ah);
            notes.add(pieces + " piece(s) drawn apart by a thin gap (a pictogram's leg or skirt) joined to what they hang from");
        }
        int[] order = c.bySize();
        int main = order[0];
        if (order.length > 1 && floatingHead(c, main, order[1])) {
            cov = cov.clone();
            joinHead(c, main, order[1], cov, aw);
            c = halfCovered(cov, aw, ah);
            order = c.bySize();
            main = order[0];
            notes.add("a separate head above the body (a pictogram's) was joined to it");
        }
        if (order.length > 1 && c.area[order[1]] >= SECOND_CHARACTER * c.area[main]) {
            int similar = 1;
            while (similar < order.length && c.area[order[similar]] >= SECOND_CHARACTER * c.area[main]) {
                similar++;
            }
            throw new FitException(String.format(Locale.ROOT, "the picture shows %d separate figures of similar size "
                    + "(the largest two cover %d and %d pixels): put one character in a picture to fit it",
                    similar, (long) c.area[main] * k * k, (long) c.area[order[1]] * k * k), false);
        }
        double solid = solidShare(c, main, aw, ah);
        if (solid < MIN_SOLID) {
            throw new FitException(String.format(Locale.ROOT, "no recognisable biped: the figure is all edge, only %.1f %% "
                    + "of its %d pixels lie inside it away from the background (noise, or lines thinner than about %d "
                    + "pixels), so there is no body to fit", 100 * solid, (long) c.area[main] * k * k, 3 * k));
        }
        if (order.length > 1) {
            notes.add((order.length - 1) + " small separate opaque part(s) ignored (largest "
                    + (long) c.area[order[1]] * k * k + " pixels against the character's " + (long) c.area[main] * k * k + ")");
        }
        int bx0 = c.box[4 * main], by0 = c.box[4 * main + 1], bx1 = c.box[4 * main + 2] + 1, by1 = c.box[4 * main + 3] + 1;
        double side = Math.max(bx1 - bx0, by1 - by0);
        double f = (SIDE - 2.0 * MARGIN) / side; // cells per analysis pixel
        // The grid is anchored at the character's centroid (its alpha-weighted centre, which moves
        // continuously with the picture), on a cell corner in the middle of an even-sized grid: the
        // cells then sample the same parts of the character whatever the picture's size and block
        // size, and a mirrored picture gives exactly the mirrored grid.
        double[] centre = centroid(c, main, cov, aw, ah);
        int w = 2 * (int) Math.ceil(Math.max(centre[0] - bx0, bx1 - centre[0]) * f + MARGIN);
        int h = 2 * (int) Math.ceil(Math.max(centre[1] - by0, by1 - centre[1]) * f + MARGIN);
        double ox = centre[0] - w / 2.0 / f, oy = centre[1] - h / 2.0 / f;
        double[] integral = integral(cov, aw, ah), drawnIntegral = drawn == cov ? integral : integral(drawn, aw, ah);
        boolean[] in = new boolean[w * h];
        float[] coverage = new float[w * h];
        for (int j = 0; j < h; j++) {
            double y0 = oy + j / f, y1 = oy + (j + 1) / f;
            for (int i = 0; i < w; i++) {
                double x0 = ox + i / f, x1 = ox + (i + 1) / f;
                double a = at(integral, aw, ah, x1, y1) - at(integral, aw, ah, x0, y1)
                        - at(integral, aw, ah, x1, y0) + at(integral, aw, ah, x0, y0);
                in[j * w + i] = a >= 0.5 * (x1 - x0) * (y1 - y0);
                if (drawnIntegral != integral) {
                    a = at(drawnIntegral, aw, ah, x1, y1) - at(drawnIntegral, aw, ah, x0, y1)
                            - at(drawnIntegral, aw, ah, x1, y0) + at(drawnIntegral, aw, ah, x0, y0);
                }
                coverage[j * w + i] = (float) Math.max(0, Math.min(1, a / ((x1 - x0) * (y1 - y0))));
            }
        }
        keepLargest(in, w, h);
        fillSmallHoles(in, w, h, Math.pow(0.04 * SIDE, 2));
        for (int i = 0; i < in.length; i++) { // what was dropped (specks) or filled in (small holes)
            if (!in[i]) {
                coverage[i] = Math.min(0.49f, coverage[i]);
            } else if (drawn == cov) {
                coverage[i] = Math.max(0.5f, coverage[i]);
            }
        }
        return new WorkMask(w, h, in, coverage, k / f, ox * k, oy * k, notes);
    }

    /** The components of the cells at least half covered ({@code cov} 0..1 per cell of an {@code aw} x {@code ah} grid). */
    static Components halfCovered(float[] cov, int aw, int ah) {
        boolean[] on = new boolean[cov.length];
        for (int i = 0; i < on.length; i++) {
            on[i] = cov[i] >= 0.5f;
        }
        return Components.of(on, aw, ah);
    }

    /** The share of component {@code id}'s cells whose eight neighbours all belong to it. */
    private static double solidShare(Components c, int id, int aw, int ah) {
        long inside = 0;
        int[] b = c.box;
        for (int y = Math.max(1, b[4 * id + 1]); y <= Math.min(ah - 2, b[4 * id + 3]); y++) {
            for (int x = Math.max(1, b[4 * id]); x <= Math.min(aw - 2, b[4 * id + 2]); x++) {
                boolean all = true;
                for (int dy = -1; dy <= 1 && all; dy++) {
                    for (int dx = -1; dx <= 1 && all; dx++) {
                        all = c.label[(y + dy) * aw + x + dx] == id;
                    }
                }
                inside += all ? 1 : 0;
            }
        }
        return (double) inside / c.area[id];
    }

    /**
     * True when component {@code b} is a head drawn apart from body {@code a}, as pictograms do:
     * smaller, wholly above the body's top with a gap of at most a tenth of the figure's height,
     * centred over the body's middle half.
     */
    private static boolean floatingHead(Components c, int a, int b) {
        int[] x = c.box;
        int aTop = x[4 * a + 1], aBottom = x[4 * a + 3], bTop = x[4 * b + 1], bBottom = x[4 * b + 3];
        double aMid = (x[4 * a] + x[4 * a + 2]) / 2.0, aHalf = (x[4 * a + 2] - x[4 * a]) / 2.0;
        double bMid = (x[4 * b] + x[4 * b + 2]) / 2.0;
        int gap = aTop - bBottom;
        return c.area[b] < c.area[a] && gap > 0 && gap <= 0.1 * (aBottom - bTop)
                && Math.abs(bMid - aMid) <= 0.5 * aHalf && bBottom - bTop < aBottom - aTop;
    }

    /** Draws a neck, a third of the head's width, across the gap between a floating head and its body. */
    private static void joinHead(Components c, int body, int head, float[] cov, int aw) {
        int[] x = c.box;
        double mid = (x[4 * head] + x[4 * head + 2]) / 2.0, half = (x[4 * head + 2] - x[4 * head]) / 6.0;
        for (int col = (int) Math.round(mid - half); col <= (int) Math.round(mid + half); col++) {
            int last = -1, first = -1;
            for (int y = x[4 * head + 1]; y <= x[4 * body + 3]; y++) {
                int l = c.label[y * aw + col];
                if (l == head) {
                    last = y;
                } else if (l == body && last >= 0) {
                    first = y;
                    break;
                }
            }
            if (last >= 0 && first > last) {
                for (int y = last + 1; y < first; y++) {
                    cov[y * aw + col] = 1;
                }
            }
        }
    }

    /**
     * The alpha-weighted centre of component {@code id} and its fringe (the partly opaque blocks
     * touching it), in analysis pixels.
     */
    private static double[] centroid(Components c, int id, float[] cov, int aw, int ah) {
        double sx = 0, sy = 0, sum = 0;
        int x0 = Math.max(0, c.box[4 * id] - 1), y0 = Math.max(0, c.box[4 * id + 1] - 1);
        int x1 = Math.min(aw - 1, c.box[4 * id + 2] + 1), y1 = Math.min(ah - 1, c.box[4 * id + 3] + 1);
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                if (cov[y * aw + x] > 0 && touches(c.label, aw, ah, x, y, id)) {
                    double a = cov[y * aw + x];
                    sx += a * (x + 0.5);
                    sy += a * (y + 0.5);
                    sum += a;
                }
            }
        }
        return new double[]{sx / sum, sy / sum};
    }

    private static boolean touches(int[] label, int aw, int ah, int x, int y, int id) {
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int xx = x + dx, yy = y + dy;
                if (xx >= 0 && yy >= 0 && xx < aw && yy < ah && label[yy * aw + xx] == id) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Alpha averaged over k x k blocks, 0..1 (outside the picture counts as transparent). */
    private static float[] blockCoverage(BufferedImage p, int k, int aw, int ah) {
        int pw = p.getWidth(), ph = p.getHeight();
        float[] sum = new float[aw * ah];
        int[] data = directPixels(p);
        int[] row = data == null ? new int[pw] : null;
        for (int y = 0; y < ph; y++) {
            int off = 0;
            int[] src = data;
            if (data == null) {
                p.getRGB(0, y, pw, 1, row, 0, pw);
                src = row;
            } else {
                off = y * pw;
            }
            int base = (y / k) * aw;
            for (int x = 0; x < pw; x++) {
                int a = src[off + x] >>> 24;
                if (a != 0) {
                    sum[base + x / k] += a;
                }
            }
        }
        float norm = 1f / (255f * k * k);
        for (int i = 0; i < sum.length; i++) {
            sum[i] *= norm;
        }
        return sum;
    }

    /** The ARGB pixel array when the picture is a plain TYPE_INT_ARGB one, else null. */
    private static int[] directPixels(BufferedImage p) {
        if (p.getType() != BufferedImage.TYPE_INT_ARGB || !(p.getRaster().getDataBuffer() instanceof DataBufferInt db)
                || !(p.getSampleModel() instanceof SinglePixelPackedSampleModel sm)
                || sm.getScanlineStride() != p.getWidth() || p.getRaster().getSampleModelTranslateX() != 0
                || p.getRaster().getSampleModelTranslateY() != 0 || db.getNumBanks() != 1 || db.getOffset() != 0) {
            return null;
        }
        return db.getData();
    }

    private static double[] integral(float[] cov, int aw, int ah) {
        double[] s = new double[(aw + 1) * (ah + 1)];
        for (int y = 0; y < ah; y++) {
            double run = 0;
            for (int x = 0; x < aw; x++) {
                run += cov[y * aw + x];
                s[(y + 1) * (aw + 1) + x + 1] = s[y * (aw + 1) + x + 1] + run;
            }
        }
        return s;
    }

    /** The integral image at a fractional position (bilinear, which is exact for per-pixel constant coverage). */
    private static double at(double[] s, int aw, int ah, double x, double y) {
        x = Math.max(0, Math.min(aw, x));
        y = Math.max(0, Math.min(ah, y));
        int x0 = Math.min(aw - 1, (int) x), y0 = Math.min(ah - 1, (int) y);
        double fx = x - x0, fy = y - y0;
        int r = aw + 1;
        double a = s[y0 * r + x0], b = s[y0 * r + x0 + 1], c = s[(y0 + 1) * r + x0], d = s[(y0 + 1) * r + x0 + 1];
        return a * (1 - fx) * (1 - fy) + b * fx * (1 - fy) + c * (1 - fx) * fy + d * fx * fy;
    }

    private static void keepLargest(boolean[] in, int w, int h) {
        Components c = Components.of(in, w, h);
        if (c.count() <= 1) {
            return;
        }
        int main = c.bySize()[0];
        for (int i = 0; i < in.length; i++) {
            in[i] = c.label[i] == main;
        }
    }

    /**
     * Fills enclosed background areas smaller than {@code maxArea} cells that are also compact (specks),
     * but keeps the gap of an arm on the hip, however thin: a hole at least twice the side of
     * {@code maxArea} long.
     */
    private static void fillSmallHoles(boolean[] in, int w, int h, double maxArea) {
        boolean[] out = new boolean[in.length];
        for (int i = 0; i < in.length; i++) {
            out[i] = !in[i];
        }
        Components c = Components.of(out, w, h);
        for (int id = 1; id <= c.count(); id++) {
            int[] b = c.box;
            boolean border = b[4 * id] == 0 || b[4 * id + 1] == 0 || b[4 * id + 2] == w - 1 || b[4 * id + 3] == h - 1;
            double extent = Math.max(b[4 * id + 2] - b[4 * id], b[4 * id + 3] - b[4 * id + 1]) + 1;
            if (!border && c.area[id] < maxArea && extent < 2 * Math.sqrt(maxArea)) {
                for (int i = 0; i < in.length; i++) {
                    if (c.label[i] == id) {
                        in[i] = true;
                    }
                }
            }
        }
    }
}
