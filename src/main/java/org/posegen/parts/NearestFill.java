package org.posegen.parts;

/**
 * Fills unknown pixels with the colour of the nearest known pixel (two raster passes that hand the
 * nearest known site on to their neighbours, as a distance transform does). Where a part's pattern
 * runs across the boundary of the hidden area, as the stripes of a shirt under a hanging arm, the
 * pattern continues into it unblurred; a diffusion fill would average the stripes into one colour.
 */
final class NearestFill {
    private NearestFill() {
    }

    /**
     * Fills {@code rgb} (0xRRGGBB per pixel of a {@code w x h} box) where {@code known} is false, for
     * the pixels where {@code wanted} is true; known pixels and unwanted ones are left as they are.
     * With no known pixel at all nothing changes.
     */
    static void fill(int[] rgb, boolean[] known, boolean[] wanted, int w, int h) {
        int[] site = sites(known, w, h);
        if (site == null) {
            return;
        }
        for (int i = 0; i < site.length; i++) {
            if (wanted[i] && !known[i]) {
                rgb[i] = rgb[site[i]];
            }
        }
    }

    /**
     * Per pixel of a {@code w x h} box the index of the nearest pixel where {@code known} is true
     * (a known pixel is its own), or null when no pixel is known.
     */
    static int[] sites(boolean[] known, int w, int h) {
        int n = w * h;
        int[] site = new int[n];
        boolean any = false;
        for (int i = 0; i < n; i++) {
            site[i] = known[i] ? i : -1;
            any |= known[i];
        }
        if (!any) {
            return null;
        }
        int[] xs = new int[n], ys = new int[n]; // each pixel's x and y, so a distance needs no division
        for (int i = 0; i < n; i++) {
            xs[i] = i % w;
            ys[i] = i / w;
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                if (x > 0) {
                    relax(site, i, i - 1, x, y, xs, ys);
                }
                if (y > 0) {
                    relax(site, i, i - w, x, y, xs, ys);
                    if (x > 0) {
                        relax(site, i, i - w - 1, x, y, xs, ys);
                    }
                    if (x < w - 1) {
                        relax(site, i, i - w + 1, x, y, xs, ys);
                    }
                }
            }
        }
        for (int y = h - 1; y >= 0; y--) {
            for (int x = w - 1; x >= 0; x--) {
                int i = y * w + x;
                if (x < w - 1) {
                    relax(site, i, i + 1, x, y, xs, ys);
                }
                if (y < h - 1) {
                    relax(site, i, i + w, x, y, xs, ys);
                    if (x < w - 1) {
                        relax(site, i, i + w + 1, x, y, xs, ys);
                    }
                    if (x > 0) {
                        relax(site, i, i + w - 1, x, y, xs, ys);
                    }
                }
            }
        }
        return site;
    }

    private static void relax(int[] site, int i, int j, int x, int y, int[] xs, int[] ys) {
        int s = site[j];
        if (s < 0 || s == site[i]) {
            return;
        }
        if (site[i] < 0 || d2(site[i], x, y, xs, ys) > d2(s, x, y, xs, ys)) {
            site[i] = s;
        }
    }

    private static long d2(int s, int x, int y, int[] xs, int[] ys) {
        long dx = xs[s] - x, dy = ys[s] - y;
        return dx * dx + dy * dy;
    }
}
