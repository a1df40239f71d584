package org.posegen.parts;

import java.util.Arrays;

/**
 * One level of {@link PatchFill}'s pyramid over a part's box: colours (0xRRGGBB), which pixels are
 * seen (hold the part's colour, so patches compare them), which of those are known (may be copied:
 * seen and not on a drawn line) and which are to fill, plus per pixel to fill its source, the known
 * pixel it copies. Distances between 5 x 5 patches are measured here. Pixels are indices into the
 * level's {@code w x h} box, row by row. Not thread-safe; one fill owns its levels.
 */
final class PatchLevel {
    /** Patch radius in pixels (patches are 2 r + 1 square). */
    static final int RADIUS = 2;
    /** Pixels in a patch. */
    static final int AREA = (2 * RADIUS + 1) * (2 * RADIUS + 1);
    /** What a patch pixel the source patch does not see costs: a squared difference of 128 per channel. */
    static final int MISSING = 3 * 128 * 128;

    final int w;
    final int h;
    final int[] rgb;
    final boolean[] seen;
    final boolean[] known;
    final boolean[] target;
    /** The pixels to fill, row by row. */
    final int[] holes;
    /** Per pixel to fill its source, -1 elsewhere and before one is chosen. */
    final int[] match;
    /** Pixels to fill that hold a colour already: all of them once a level is started. */
    boolean[] filled;
    private int[] sites;

    PatchLevel(int w, int h, int[] rgb, boolean[] seen, boolean[] known, boolean[] target) {
        this.w = w;
        this.h = h;
        this.rgb = rgb;
        this.seen = seen;
        this.known = known;
        this.target = target;
        int n = 0;
        for (boolean t : target) {
            n += t ? 1 : 0;
        }
        holes = new int[n];
        for (int i = 0, k = 0; i < target.length; i++) {
            if (target[i]) {
                holes[k++] = i;
            }
        }
        match = new int[w * h];
        Arrays.fill(match, -1);
        filled = target;
    }

    /** The nearest known pixel to pixel i (its own index when known), -1 with none known. */
    int nearest(int i) {
        if (sites == null) {
            sites = NearestFill.sites(known, w, h);
        }
        return sites == null ? -1 : sites[i];
    }

    /** The known pixel at (x, y), or -1 when it is off the box or not known. */
    int source(int x, int y) {
        return x >= 0 && y >= 0 && x < w && y < h && known[y * w + x] ? y * w + x : -1;
    }

    int knownCount() {
        int n = 0;
        for (boolean k : known) {
            n += k ? 1 : 0;
        }
        return n;
    }

    /**
     * The level halved: a pixel is to fill where any of its four is; otherwise seen where at least two
     * are (their mean colour) and known where at least two are known.
     */
    PatchLevel halved() {
        int hw = (w + 1) / 2, hh = (h + 1) / 2;
        int[] c = new int[hw * hh];
        boolean[] s = new boolean[hw * hh], k = new boolean[hw * hh], t = new boolean[hw * hh];
        for (int y = 0; y < hh; y++) {
            for (int x = 0; x < hw; x++) {
                int r = 0, g = 0, b = 0, n = 0, nk = 0;
                boolean fill = false;
                for (int q = 0; q < 4; q++) {
                    int fx = 2 * x + (q & 1), fy = 2 * y + (q >> 1);
                    if (fx >= w || fy >= h) {
                        continue;
                    }
                    int i = fy * w + fx;
                    fill |= target[i];
                    nk += known[i] ? 1 : 0;
                    if (seen[i]) {
                        r += (rgb[i] >> 16) & 0xFF;
                        g += (rgb[i] >> 8) & 0xFF;
                        b += rgb[i] & 0xFF;
                        n++;
                    }
                }
                int j = y * hw + x;
                t[j] = fill;
                s[j] = !fill && n >= 2;
                k[j] = s[j] && nk >= 2;
                if (n > 0) {
                    c[j] = (r / n) << 16 | (g / n) << 8 | (b / n);
                }
            }
        }
        return new PatchLevel(hw, hh, c, s, k, t);
    }

    /**
     * Mean squared colour difference (times 256) between the patch round (x, y) and the patch round
     * pixel s, over the pixels of the first that are seen or filled; where the second's pixel is not
     * seen (or off the box) the pair costs {@link #MISSING}, so a source beside a hole does not match by
     * comparing only the few pixels it has. Long.MAX_VALUE when nothing compares, or as soon as the
     * sum is sure to exceed {@code limit}.
     */
    long distance(int x, int y, int s, long limit) {
        int sx = s % w, sy = s / w, count = 0;
        long sum = 0;
        for (int dy = -RADIUS; dy <= RADIUS; dy++) {
            int ty = y + dy, qy = sy + dy;
            if (ty < 0 || ty >= h) {
                continue;
            }
            for (int dx = -RADIUS; dx <= RADIUS; dx++) {
                int tx = x + dx, qx = sx + dx;
                int t = ty * w + tx;
                if (tx < 0 || tx >= w || !(seen[t] || filled[t])) {
                    continue;
                }
                count++;
                int q = qy * w + qx;
                if (qx < 0 || qy < 0 || qx >= w || qy >= h || !seen[q]) {
                    sum += MISSING;
                    continue;
                }
                int a = rgb[t], b = rgb[q];
                int dr = ((a >> 16) & 0xFF) - ((b >> 16) & 0xFF);
                int dg = ((a >> 8) & 0xFF) - ((b >> 8) & 0xFF);
                int db = (a & 0xFF) - (b & 0xFF);
                sum += dr * dr + dg * dg + db * db;
            }
            if (256 * sum / AREA > limit) {
                return Long.MAX_VALUE; // worse than the best already, whatever the rest of the patch holds
            }
        }
        return count == 0 ? Long.MAX_VALUE : 256 * sum / count;
    }
}
