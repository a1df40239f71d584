package org.posegen.parts;

import java.util.Arrays;
import java.util.BitSet;

/**
 * The outline a part's hidden pixels end in. A part drawn with a dark outline (clip art) shows its
 * outline only where it meets the background; where a limb lay over its side, the picture never drew
 * the side, and the patch fill continues the part's colours up to the end of its hidden pixels. When
 * the limb moves away, that end is the part's new side: this draws the part's own outline there, in
 * the part's outline colour and width, on the hidden pixels within the outline's width of where the
 * part ends towards the background or towards a part drawn in front of it (what moves away). Toward a
 * part drawn behind it (a thigh under the torso) no line is drawn, since the picture drew none there.
 *
 * <p>A part is outlined when the median colour of the pixels along its silhouette is dark (grey level
 * at most {@link #DARKEST}), most of its pixels to some depth from the silhouette are near that colour
 * (that depth, in whole pixels, is the outline's width), and its inside is not mostly that colour. The
 * outline is drawn in that colour. A part without such an outline (a
 * flat drawing) is left as the fill made it. Works on one part's texture box, in place; static.
 */
final class HiddenOutline {
    /** An outline's colour is no lighter than this grey level (of 255). */
    static final int DARKEST = 80;
    /** A pixel within this many levels of the outline's colour in every channel is drawn in it. */
    static final int NEAR = 40;
    /** A part whose inside is more than this share in the outline's colour is not outlined but drawn in that colour. */
    static final double SOLID = 0.3;
    /** The deepest outline measured, in pixels. */
    static final int MAX_WIDTH = 16;
    /** Fewer silhouette or inside pixels than this: too little to tell an outline. */
    private static final int FEWEST = 24;

    private HiddenOutline() {
    }

    /**
     * Draws part {@code p}'s outline on its hidden pixels where they end.
     *
     * @param t      the part's texture over its box {@code x0, y0, bw, bh} (straight ARGB), changed in place
     * @param hidden the hidden pixels, as box indices
     * @param label  the picture's part labels (-1 transparent), {@code w} wide
     * @param argb   the picture
     * @param full   the picture's largest alpha (what counts as fully opaque)
     */
    static void draw(int[] t, BitSet hidden, int x0, int y0, int bw, int bh, short[] label, int[] argb, int w,
                     PartGroups groups, short p, int full) {
        if (hidden.isEmpty()) {
            return;
        }
        int h = label.length / w;
        int pw = bw + 2, ph = bh + 2; // the box and a 1-pixel margin
        boolean[] background = new boolean[pw * ph], exposed = new boolean[pw * ph];
        boolean[] own = new boolean[pw * ph];
        for (int y = 0; y < ph; y++) {
            for (int x = 0; x < pw; x++) {
                int px = x0 + x - 1, py = y0 + y - 1, k = y * pw + x;
                int l = px < 0 || py < 0 || px >= w || py >= h ? -1 : label[py * w + px];
                boolean inBox = x >= 1 && y >= 1 && x <= bw && y <= bh;
                boolean hid = inBox && hidden.get((y - 1) * bw + x - 1);
                own[k] = l == p;
                background[k] = l < 0;
                exposed[k] = !own[k] && !hid && (l < 0 || groups.drawRank(l) > groups.drawRank(p));
            }
        }
        int[] depth = Chamfer.distance(pw, ph, background);
        int[] colour = new int[pw * ph]; // RGB of the part's fully opaque own pixels, -1 elsewhere
        int[][] ch = new int[3][own.length];
        int silhouette = 0;
        for (int k = 0; k < own.length; k++) {
            int c = own[k] ? argb[(y0 + k / pw - 1) * w + x0 + k % pw - 1] : 0;
            colour[k] = own[k] && (c >>> 24) >= full ? c & 0xFFFFFF : -1;
            if (colour[k] >= 0 && depth[k] <= 2 * Chamfer.UNIT) {
                ch[0][silhouette] = (c >> 16) & 0xFF;
                ch[1][silhouette] = (c >> 8) & 0xFF;
                ch[2][silhouette] = c & 0xFF;
                silhouette++;
            }
        }
        if (silhouette < FEWEST) {
            return;
        }
        int line = (median(ch[0], silhouette) << 16) | (median(ch[1], silhouette) << 8) | median(ch[2], silhouette);
        if (luminance(line) > DARKEST) {
            return;
        }
        int width = 0;
        for (int d = 1; d <= MAX_WIDTH; d++) { // pixels about d deep: most of them in the outline's colour
            int[] n = count(colour, depth, d * Chamfer.UNIT - 1, d * Chamfer.UNIT + 1, line);
            if (n[0] == 0 || 2 * n[1] < n[0]) {
                break;
            }
            width = d;
        }
        int[] inside = count(colour, depth, (width + 3) * Chamfer.UNIT, Integer.MAX_VALUE, line);
        if (width == 0 || inside[0] < FEWEST || inside[1] > SOLID * inside[0]) {
            return; // no outline, or a part drawn all in the outline's colour
        }
        int[] toEnd = Chamfer.distance(pw, ph, exposed);
        for (int j = hidden.nextSetBit(0); j >= 0; j = hidden.nextSetBit(j + 1)) {
            int k = (j / bw + 1) * pw + j % bw + 1;
            if (toEnd[k] <= width * Chamfer.UNIT) {
                t[j] = (t[j] & 0xFF000000) | line;
            }
        }
    }

    /** How many of the pixels with {@code colour} at chamfer depth lo..hi there are, and how many of them are near {@code line}. */
    private static int[] count(int[] colour, int[] depth, int lo, int hi, int line) {
        int n = 0, near = 0;
        for (int k = 0; k < colour.length; k++) {
            if (colour[k] >= 0 && depth[k] >= lo && depth[k] <= hi) {
                n++;
                near += near(colour[k], line) ? 1 : 0;
            }
        }
        return new int[]{n, near};
    }

    /** Whether RGB {@code c} is within {@link #NEAR} levels of {@code line} in every channel. */
    private static boolean near(int c, int line) {
        return Math.abs(((c >> 16) & 0xFF) - ((line >> 16) & 0xFF)) <= NEAR
                && Math.abs(((c >> 8) & 0xFF) - ((line >> 8) & 0xFF)) <= NEAR
                && Math.abs((c & 0xFF) - (line & 0xFF)) <= NEAR;
    }

    /** Grey level 0..255. */
    private static int luminance(int c) {
        return (299 * ((c >> 16) & 0xFF) + 587 * ((c >> 8) & 0xFF) + 114 * (c & 0xFF)) / 1000;
    }

    private static int median(int[] v, int n) {
        int[] s = Arrays.copyOf(v, n);
        Arrays.sort(s);
        return s[n / 2];
    }
}
