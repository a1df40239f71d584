package org.posegen.parts;

/**
 * Drawn lines among a part's pixels, told apart from the edges of its colour areas: a pixel is on a
 * line where it is darker, by at least {@link #DEPTH} grey levels, than the grey-level closing of the
 * part's pixels (the largest grey within {@code r} pixels, then the smallest of those within {@code r}
 * again; a black top-hat), so a dark stroke narrower than 2 r + 1 pixels is a line, while both sides
 * of an edge between two wider areas (the border of a stripe, of a check) are not. Pixels of other
 * parts and the background take no part. Runs in time linear in the box (van Herk / Gil-Werman
 * running extremes); allocates per call; stateless.
 */
final class DarkLines {
    /** How much darker than its closing a pixel must be to be on a line, in grey levels of 255. */
    static final int DEPTH = 48;

    private DarkLines() {
    }

    /** Per pixel of the {@code w x h} box, true where a pixel the part holds ({@code seen}) is on a drawn line. */
    static boolean[] of(int[] rgb, boolean[] seen, int w, int h, int r) {
        return of(rgb, seen, w, h, r, DEPTH);
    }

    /** The same with another depth: how much darker than its closing a line pixel is, in grey levels of 255. */
    static boolean[] of(int[] rgb, boolean[] seen, int w, int h, int r, int depth) {
        int n = w * h;
        int[] grey = new int[n], a = new int[n];
        for (int i = 0; i < n; i++) {
            int c = rgb[i];
            grey[i] = seen[i] ? (((c >> 16) & 0xFF) + ((c >> 8) & 0xFF) + (c & 0xFF)) / 3 : -1;
            a[i] = grey[i] < 0 ? 0 : grey[i]; // nothing there: never the largest
        }
        extremes(a, w, h, r, true);
        for (int i = 0; i < n; i++) {
            a[i] = grey[i] < 0 ? 255 : a[i]; // nothing there: never the smallest
        }
        extremes(a, w, h, r, false);
        boolean[] line = new boolean[n];
        for (int i = 0; i < n; i++) {
            line[i] = grey[i] >= 0 && a[i] - grey[i] >= depth;
        }
        return line;
    }

    /** In place: the largest (or smallest) value within r pixels (a square), rows then columns. */
    private static void extremes(int[] a, int w, int h, int r, boolean largest) {
        int m = Math.max(w, h);
        int[] line = new int[m], out = new int[m], pre = new int[m], suf = new int[m];
        for (int y = 0; y < h; y++) {
            System.arraycopy(a, y * w, line, 0, w);
            running(line, w, r, largest, out, pre, suf);
            System.arraycopy(out, 0, a, y * w, w);
        }
        for (int x = 0; x < w; x++) {
            for (int y = 0; y < h; y++) {
                line[y] = a[y * w + x];
            }
            running(line, h, r, largest, out, pre, suf);
            for (int y = 0; y < h; y++) {
                a[y * w + x] = out[y];
            }
        }
    }

    /**
     * out[i] = the extreme of v[i - r .. i + r] (clamped to 0 .. n - 1): blocks of 2 r + 1, the
     * extreme from each block's start (pre) and to its end (suf); a window is one block's suffix and
     * the next one's prefix.
     */
    private static void running(int[] v, int n, int r, boolean largest, int[] out, int[] pre, int[] suf) {
        int k = 2 * r + 1;
        for (int i = 0, c = 0; i < n; i++, c = c + 1 == k ? 0 : c + 1) {
            pre[i] = c == 0 ? v[i] : pick(pre[i - 1], v[i], largest);
        }
        for (int i = n - 1, c = (n - 1) % k; i >= 0; i--, c = c == 0 ? k - 1 : c - 1) {
            suf[i] = i == n - 1 || c == k - 1 ? v[i] : pick(suf[i + 1], v[i], largest);
        }
        for (int i = 0, c = 0; i < n; i++) {
            int lo = i - r, hi = i + r;
            if (lo < 0 || hi >= n) { // a window cut by an end of the line
                int e = v[Math.max(0, lo)];
                for (int j = Math.max(0, lo) + 1; j <= Math.min(n - 1, hi); j++) {
                    e = pick(e, v[j], largest);
                }
                out[i] = e;
                continue;
            }
            out[i] = c == 0 ? pre[hi] : pick(suf[lo], pre[hi], largest); // c: lo's place in its block
            c = c + 1 == k ? 0 : c + 1;
        }
    }

    private static int pick(int a, int b, boolean largest) {
        return largest ? Math.max(a, b) : Math.min(a, b);
    }
}
