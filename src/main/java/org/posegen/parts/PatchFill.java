package org.posegen.parts;

/**
 * Fills unknown pixels from patches of a part's own pixels (PatchMatch, Barnes et al. 2009): every
 * pixel to fill takes the colour of the centre of the known patch most like the 5 x 5 patch around
 * it ({@link PatchLevel#distance}), so stripes, checks and other textures running into the hole
 * continue into it, and a line drawn beside the hole is not smeared across it as a nearest-pixel fill
 * smears it. Besides the known pixels, the part's other pixels that are not on a drawn line
 * ({@link DarkLines}: the edges of its stripes and checks) are copied too; pixels on a line are
 * compared but never copied.
 *
 * <p>Coarse to fine: the box is halved ({@link PatchLevel#halved}) until a hole is at most two
 * patches wide. On the coarsest level the pixels to fill are matched one by one, the one whose patch
 * sees the most first (as Criminisi et al. 2004 order an exemplar fill), each trying its nearest known
 * pixel ({@link NearestFill#sites}), its filled neighbours' sources shifted by one, the pattern's own
 * repeat offsets ({@link PatchOffsets}) and known pixels at random; so a pattern grows in from where
 * most of it is seen. Then on every level the matches improve in alternating scans (neighbours'
 * sources shifted, random tries at halving distances up to {@link #SEARCH} pixels of that level) and
 * go doubled to the next finer level as its start (the same offset to the source). Levels holding more
 * than {@link #ITERATE_MAX} pixels to fill only take their coarser level's offsets, so the cost stays
 * bounded on large pictures while every pixel still copies a known pixel at full resolution. A fill
 * never makes a colour the known pixels do not have.
 *
 * <p>Deterministic (a fixed random sequence). Allocates per call (a few arrays per level); holds no
 * state, so calls on different arrays may run on different threads.
 */
final class PatchFill {
    /** Alternating scans per improved level. */
    static final int PASSES = 2;
    /** Farthest a random try lies from a pixel's current match, in pixels of its level. */
    static final int SEARCH = 32;
    /** A level with more pixels to fill than this is given its coarser level's matches unimproved. */
    static final int ITERATE_MAX = 1 << 13;
    /** Most halvings. */
    static final int MAX_LEVELS = 6;

    private static final int SIDE = 2 * PatchLevel.RADIUS + 1;

    private PatchFill() {
    }

    /**
     * The best source found so far for one pixel to fill, at (x, y) of its level, and its patch
     * distance; one per level, started again for each pixel.
     */
    private static final class Best {
        final PatchLevel v;
        int x;
        int y;
        int source;
        long d;

        Best(PatchLevel v) {
            this.v = v;
        }

        Best start(int x, int y, int source) {
            this.x = x;
            this.y = y;
            this.source = source;
            this.d = source < 0 ? Long.MAX_VALUE : v.distance(x, y, source, Long.MAX_VALUE);
            return this;
        }

        /** Takes source s (a known pixel, or -1 for none) if its patch is nearer. */
        void consider(int s) {
            if (s >= 0 && s != source) {
                long e = v.distance(x, y, s, d);
                if (e < d) {
                    d = e;
                    source = s;
                }
            }
        }

        /** Considers the source of the pixel to fill at (nx, ny), shifted by the step from there to here. */
        void considerNeighbour(int nx, int ny) {
            int m = nx < 0 || ny < 0 || nx >= v.w || ny >= v.h ? -1 : v.match[ny * v.w + nx];
            consider(m < 0 ? -1 : v.source(m % v.w + x - nx, m / v.w + y - ny));
        }
    }

    /**
     * Fills {@code rgb} (0xRRGGBB per pixel of a {@code w x h} box) where {@code known} is false, for
     * the pixels where {@code wanted} is true, copying known pixels only; {@code seen} pixels (known
     * ones and others of the part, such as its drawn lines, whose colours {@code rgb} holds) are
     * compared with. Pixels not to fill are left as they are. With no known pixel nothing changes.
     */
    static void fill(int[] rgb, boolean[] seen, boolean[] known, boolean[] wanted, int w, int h) {
        boolean[] target = new boolean[w * h], sees = new boolean[w * h], sources = new boolean[w * h];
        boolean anyKnown = false;
        for (int i = 0; i < target.length; i++) {
            target[i] = wanted[i] && !known[i];
            sees[i] = (seen[i] || known[i]) && !target[i];
            anyKnown |= known[i];
        }
        boolean[] line = DarkLines.of(rgb, sees, w, h, lineRadius(w, h));
        for (int i = 0; i < target.length; i++) {
            sources[i] = known[i] || (sees[i] && !line[i]);
        }
        PatchLevel[] levels = new PatchLevel[MAX_LEVELS + 1];
        levels[0] = new PatchLevel(w, h, rgb, sees, sources, target);
        if (!anyKnown || levels[0].holes.length == 0) {
            return;
        }
        int finest = 0; // the finest level that is improved
        while (finest < MAX_LEVELS && levels[finest].holes.length > ITERATE_MAX) {
            levels[finest + 1] = levels[finest].halved();
            finest++;
        }
        int start = finest, width = holeWidth(levels[finest]);
        while (start < MAX_LEVELS && width > 2 * SIDE && Math.min(levels[start].w, levels[start].h) >= 4 * SIDE) {
            PatchLevel next = levels[start].halved();
            if (next.knownCount() < SIDE * SIDE) {
                break;
            }
            levels[++start] = next;
            width /= 2;
        }
        long[] random = {0x9E3779B97F4A7C15L};
        grow(levels[start], PatchOffsets.of(levels[start]), random);
        improve(levels[start], random);
        for (int l = start - 1; l >= 0; l--) {
            upsample(levels[l + 1], levels[l]);
            if (l >= finest) {
                improve(levels[l], random);
            } else {
                copy(levels[l]);
            }
            levels[l + 1] = null;
        }
    }

    /**
     * Half the widest stroke taken for a drawn line in a box of w x h pixels: 3 pixels, or a 300th of
     * the box's diagonal in a larger box (a drawing at twice the size has lines twice as thick).
     */
    static int lineRadius(int w, int h) {
        return Math.max(3, (int) Math.round(Math.hypot(w, h) / 300));
    }

    /** The farthest a pixel to fill lies from its nearest known pixel (chessboard), in pixels of the level. */
    private static int holeWidth(PatchLevel v) {
        int most = 0;
        for (int i : v.holes) {
            int s = v.nearest(i);
            most = Math.max(most, Math.max(Math.abs(i % v.w - s % v.w), Math.abs(i / v.w - s / v.w)));
        }
        return most;
    }

    /** The first matches, most seen first (see the class comment). */
    private static void grow(PatchLevel v, int[] offsets, long[] random) {
        int w = v.w, h = v.h, r = PatchLevel.RADIUS;
        v.filled = new boolean[w * h];
        Best probe = new Best(v);
        int[] seen = new int[w * h]; // per pixel to fill the seen or filled pixels of its patch
        int[][] bucket = new int[PatchLevel.AREA + 1][];
        int[] size = new int[PatchLevel.AREA + 1];
        for (int i : v.holes) {
            int x = i % w, y = i / w;
            for (int dy = Math.max(0, y - r); dy <= Math.min(h - 1, y + r); dy++) {
                for (int dx = Math.max(0, x - r); dx <= Math.min(w - 1, x + r); dx++) {
                    seen[i] += v.seen[dy * w + dx] ? 1 : 0;
                }
            }
            push(bucket, size, seen[i], i);
        }
        for (int top = PatchLevel.AREA; top >= 0; ) {
            if (size[top] == 0) {
                top--;
                continue;
            }
            int i = bucket[top][--size[top]];
            if (v.filled[i] || seen[i] != top) {
                continue; // filled, or pushed again since with more seen
            }
            int x = i % w, y = i / w;
            Best best = probe.start(x, y, v.nearest(i));
            for (int dy = y - 1; dy <= y + 1; dy++) {
                for (int dx = x - 1; dx <= x + 1; dx++) {
                    best.considerNeighbour(dx, dy);
                }
            }
            repeat(best, offsets);
            search(best, random);
            v.match[i] = best.source;
            v.rgb[i] = v.rgb[best.source];
            v.filled[i] = true;
            for (int dy = Math.max(0, y - r); dy <= Math.min(h - 1, y + r); dy++) {
                for (int dx = Math.max(0, x - r); dx <= Math.min(w - 1, x + r); dx++) {
                    int j = dy * w + dx;
                    if (v.target[j] && !v.filled[j]) {
                        push(bucket, size, ++seen[j], j);
                        top = Math.max(top, seen[j]);
                    }
                }
            }
        }
        v.filled = v.target;
    }

    private static void push(int[][] bucket, int[] size, int k, int i) {
        if (bucket[k] == null) {
            bucket[k] = new int[64];
        } else if (size[k] == bucket[k].length) {
            bucket[k] = java.util.Arrays.copyOf(bucket[k], 2 * size[k]);
        }
        bucket[k][size[k]++] = i;
    }

    /** Considers, per offset, the nearest known pixel a whole number of it away. */
    private static void repeat(Best best, int[] offsets) {
        PatchLevel v = best.v;
        for (int k = 0; k < offsets.length && best.d > 0; k += 2) {
            for (int m = 1; m <= 8; m++) {
                int sx = best.x + m * offsets[k], sy = best.y + m * offsets[k + 1];
                if (sx < 0 || sy < 0 || sx >= v.w || sy >= v.h) {
                    break;
                }
                int s = v.source(sx, sy);
                if (s >= 0) {
                    best.consider(s);
                    break;
                }
            }
        }
    }

    /** Considers known pixels at random, at halving distances round the best source so far. */
    private static void search(Best best, long[] random) {
        PatchLevel v = best.v;
        for (int r = Math.min(SEARCH, Math.max(v.w, v.h)); r >= 1 && best.d > 0; r /= 2) {
            long z = random[0] = random[0] * 6364136223846793005L + 1442695040888963407L;
            int sx = best.source % v.w + (int) ((z >>> 40) % (2 * r + 1)) - r;
            int sy = best.source / v.w + (int) (((z >>> 16) & 0xFFFFFF) % (2 * r + 1)) - r;
            best.consider(v.source(sx, sy));
        }
    }

    /** The coarser level's matches as the finer one's start: the same offset, doubled. */
    private static void upsample(PatchLevel c, PatchLevel f) {
        for (int i : f.holes) {
            int x = i % f.w, y = i / f.w;
            int m = c.match[(y / 2) * c.w + x / 2];
            int s = -1;
            if (m >= 0) {
                int bx = 2 * (m % c.w), by = 2 * (m / c.w);
                s = f.source(bx + (x & 1), by + (y & 1));
                for (int k = 0; k < 4 && s < 0; k++) {
                    s = f.source(bx + (k & 1), by + (k >> 1));
                }
            }
            f.match[i] = s >= 0 ? s : f.nearest(i);
        }
    }

    private static void copy(PatchLevel v) {
        for (int i : v.holes) {
            if (v.match[i] >= 0) {
                v.rgb[i] = v.rgb[v.match[i]];
            }
        }
    }

    /** PatchMatch scans over the level's pixels to fill; writes their sources' colours. */
    private static void improve(PatchLevel v, long[] random) {
        copy(v);
        int w = v.w, n = v.holes.length;
        int[] match = v.match;
        Best probe = new Best(v);
        for (int pass = 0; pass < PASSES; pass++) {
            boolean forward = (pass & 1) == 0;
            int back = forward ? -1 : 1;
            for (int k = 0; k < n; k++) {
                int i = v.holes[forward ? k : n - 1 - k];
                if (match[i] < 0) {
                    continue;
                }
                Best best = probe.start(i % w, i / w, match[i]);
                if (best.d > 0) { // the neighbours' sources, shifted by one
                    best.considerNeighbour(best.x + back, best.y);
                    best.considerNeighbour(best.x, best.y + back);
                }
                search(best, random);
                match[i] = best.source;
                v.rgb[i] = v.rgb[best.source];
            }
        }
    }
}
