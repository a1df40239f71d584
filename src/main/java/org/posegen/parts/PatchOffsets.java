package org.posegen.parts;

/**
 * The offsets that carry a part's pattern onto itself most often (the statistics of patch offsets of
 * He and Sun 2012): a stripe's period, a check's two diagonals. {@link PatchFill} tries each of them
 * for every pixel it fills, so a pattern finds its phase across a hole that a random search would
 * seldom hit. Offsets are in pixels of the {@link PatchLevel} they are found on, as dx, dy pairs.
 * Stateless; allocates per call.
 */
final class PatchOffsets {
    /** Most offsets kept. */
    static final int MOST = 8;
    /** Known patches sampled. */
    static final int SAMPLES = 64;
    /** Farthest offset looked for, in pixels of the level. */
    static final int REACH = 12;
    /** A patch whose grey levels spread less than this is flat: any offset fits it, so it tells nothing. */
    static final int FLAT = 16;

    private PatchOffsets() {
    }

    /**
     * For known patches that are seen whole and are not flat, spread evenly over the level, the
     * offset to the most alike known patch within {@link #REACH} (the shortest among equals, so a
     * stripe gives its period rather than a multiple), counted both ways; the {@link #MOST} most
     * frequent (found at least twice). A flat part gives none.
     */
    static int[] of(PatchLevel v) {
        int w = v.w, h = v.h, r = PatchLevel.RADIUS, side = 2 * REACH + 1;
        int eligible = 0;
        for (int y = r; y < h - r; y++) {
            for (int x = r; x < w - r; x++) {
                eligible += structured(v, x, y) ? 1 : 0;
            }
        }
        int[] count = new int[side * side];
        int step = Math.max(1, eligible / SAMPLES), k = 0;
        for (int y = r; y < h - r; y++) {
            for (int x = r; x < w - r; x++) {
                if (!structured(v, x, y) || k++ % step != 0) {
                    continue;
                }
                long bestD = Long.MAX_VALUE;
                int best = -1, bestLen = Integer.MAX_VALUE;
                for (int dy = -REACH; dy <= REACH; dy++) {
                    for (int dx = -REACH; dx <= REACH; dx++) {
                        int len = Math.max(Math.abs(dx), Math.abs(dy));
                        int s = len <= r ? -1 : v.source(x + dx, y + dy);
                        if (s < 0) {
                            continue;
                        }
                        long d = v.distance(x, y, s, bestD);
                        if (d < bestD || (d == bestD && d < Long.MAX_VALUE && len < bestLen)) {
                            bestD = d;
                            best = (dy + REACH) * side + dx + REACH;
                            bestLen = len;
                        }
                    }
                }
                if (best >= 0) {
                    count[best]++;
                    count[count.length - 1 - best]++; // the same offset the other way
                }
            }
        }
        int[] out = new int[2 * MOST];
        int n = 0;
        for (; n < MOST; n++) {
            int top = 0;
            for (int c = 1; c < count.length; c++) {
                top = count[c] > count[top] ? c : top;
            }
            if (count[top] < 2) {
                break;
            }
            count[top] = 0;
            out[2 * n] = top % side - REACH;
            out[2 * n + 1] = top / side - REACH;
        }
        return java.util.Arrays.copyOf(out, 2 * n);
    }

    /** True where the patch round a known pixel is seen whole and not flat. */
    private static boolean structured(PatchLevel v, int x, int y) {
        if (!v.known[y * v.w + x]) {
            return false;
        }
        int lo = 255, hi = 0, r = PatchLevel.RADIUS;
        for (int dy = -r; dy <= r; dy++) {
            for (int dx = -r; dx <= r; dx++) {
                int i = (y + dy) * v.w + x + dx;
                if (!v.seen[i]) {
                    return false;
                }
                int c = v.rgb[i];
                int grey = (((c >> 16) & 0xFF) + ((c >> 8) & 0xFF) + (c & 0xFF)) / 3;
                lo = Math.min(lo, grey);
                hi = Math.max(hi, grey);
            }
        }
        return hi - lo > FLAT;
    }
}
