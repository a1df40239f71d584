package org.posegen.parts;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.List;

/**
 * One texture per part: the part's own pixels of the picture, plus its pixels hidden under parts
 * drawn in front of it, filled from the part's own pixels by patches ({@link PatchFill}): each copies
 * an own pixel that is not on or next to a drawn line, where the patch round it looks most like the
 * patch round the hidden pixel, so stripes and checks running into the hidden area continue and
 * outlines are not smeared into it.
 *
 * <p>Where a part continues under another is estimated as the pixels that the picture shows fully
 * opaque, that belong to a part drawn in front of it, and that lie inside the part's convex hull or
 * nearer to the part than to the background (up to two pixels) and within the part's half width of it (a torso under the arm that hangs over its side, under
 * a hand on the hip, under the sleeve over its shoulder), plus a ring two pixels wide
 * into any part in front of it, so the seam between neighbours never shows the background, plus
 * the back leg's cloth between the legs, under the front leg down to the crotch line ({@link Crotch}). The
 * hidden pixels keep the picture's alpha, so a part never reaches outside the picture's silhouette,
 * and lie behind the parts that cover them, so the rest pose shows the picture unchanged.
 *
 * <p>Each texture covers only its part's box (the box of its own and its hidden pixels), so the
 * layers take memory and time in proportion to the parts' areas, not to parts x picture. Immutable.
 */
public final class PartLayers {
    /** Width of the ring a part extends under the parts in front of it, in pixels. */
    static final int RING = 2;

    private final int width;
    private final int height;
    private final int[][] boxes; // per part {x, y, width, height} of its texture in picture pixels
    private final int[][] textures;
    private final BitSet[] hidden;
    private final int[] crotchSibling;
    private final BitSet[] crotch;
    private final JoinedLegs legs;

    private PartLayers(int width, int height, int[][] boxes, int[][] textures, BitSet[] hidden, int[] crotchSibling, BitSet[] crotch,
                       JoinedLegs legs) {
        this.width = width;
        this.height = height;
        this.boxes = boxes;
        this.textures = textures;
        this.hidden = hidden;
        this.crotchSibling = crotchSibling;
        this.crotch = crotch;
        this.legs = legs;
    }

    /** The layers of a part map over its picture ({@code argb}: straight ARGB, row by row). */
    public static PartLayers compute(PartMap map, int[] argb) {
        return compute(map, argb, PatchFill::fill);
    }

    /** The same with another fill of the hidden pixels (tests measure the nearest fill against it). */
    static PartLayers compute(PartMap map, int[] argb, PixelFill fill) {
        int w = map.width(), h = map.height();
        if (argb.length != w * h) {
            throw new IllegalArgumentException("picture has " + argb.length + " pixels, the part map " + w * h);
        }
        int n = map.partCount();
        PartGroups groups = map.groups();
        short[] label = map.labels();
        int maxAlpha = 0;
        for (int c : argb) {
            maxAlpha = Math.max(maxAlpha, c >>> 24);
        }
        int[][] tex = new int[n][];
        int[][] texBox = new int[n][];
        BitSet[] hid = new BitSet[n];
        BitSet[] crotch = new BitSet[n];
        int[] sibling = new int[n];
        java.util.Arrays.fill(sibling, -1);
        int[][] box = boxes(label, w, h, n);
        JoinedLegs legs = JoinedLegs.of(map, argb, box);
        boolean[] clear = new boolean[w * h];
        for (int i = 0; i < clear.length; i++) {
            clear[i] = label[i] < 0;
        }
        int[] toClear = Chamfer.distance(w, h, clear);
        int reachMax = 0;
        for (int i = 0; i < toClear.length; i++) {
            reachMax = Math.max(reachMax, toClear[i]);
        }
        for (int p = 0; p < n; p++) {
            hid[p] = new BitSet();
            crotch[p] = new BitSet();
            if (box[p] == null) {
                tex[p] = new int[0];
                texBox[p] = new int[]{0, 0, 0, 0};
                continue;
            }
            BitSet hp = new BitSet(); // picture pixel indices, while the part's box is not known
            hull(label, w, (short) p, box[p], groups, maxAlpha, argb, hp);
            nearer(label, w, h, (short) p, box[p], groups, maxAlpha, argb, toClear, reachMax, hp);
            BitSet between = new BitSet();
            sibling[p] = Crotch.mark(label, w, (short) p, groups, maxAlpha, argb, box, legs, between);
            hp.or(between);
            for (int i = hp.nextSetBit(0); i >= 0; i = hp.nextSetBit(i + 1)) { // legs drawn apart: no tongue under the other
                if (legs.apart(groups, p, label[i], i % w + 0.5, i / w + 0.5)) {
                    hp.clear(i);
                }
            }
            ring(label, w, h, (short) p, box[p], groups, maxAlpha, argb, hp);
            int x0 = box[p][0], y0 = box[p][1], x1 = box[p][2], y1 = box[p][3];
            for (int i = hp.nextSetBit(0); i >= 0; i = hp.nextSetBit(i + 1)) {
                int x = i % w, y = i / w;
                x0 = Math.min(x0, x);
                y0 = Math.min(y0, y);
                x1 = Math.max(x1, x);
                y1 = Math.max(y1, y);
            }
            int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
            int[] t = new int[bw * bh];
            tex[p] = t;
            texBox[p] = new int[]{x0, y0, bw, bh};
            for (int y = box[p][1]; y <= box[p][3]; y++) {
                for (int x = box[p][0]; x <= box[p][2]; x++) {
                    int i = y * w + x;
                    if (label[i] == p) {
                        t[(y - y0) * bw + x - x0] = argb[i];
                    }
                }
            }
            if (hp.isEmpty()) {
                continue;
            }
            int[] rgb = new int[bw * bh];
            boolean[] seen = new boolean[bw * bh];
            boolean[] known = new boolean[bw * bh];
            boolean[] wanted = new boolean[bw * bh];
            int threshold = Math.max(1, (maxAlpha + 1) / 2);
            boolean[] nearLine = new boolean[bw * bh]; // on a drawn line or next to one: not a colour to spread
            for (int y = y0; y <= y1; y++) {
                for (int x = x0; x <= x1; x++) {
                    if (onLine(argb, w, h, x, y)) {
                        for (int dy = Math.max(y0, y - 1); dy <= Math.min(y1, y + 1); dy++) {
                            for (int dx = Math.max(x0, x - 1); dx <= Math.min(x1, x + 1); dx++) {
                                nearLine[(dy - y0) * bw + dx - x0] = true;
                            }
                        }
                    }
                }
            }
            for (int y = y0; y <= y1; y++) {
                for (int x = x0; x <= x1; x++) {
                    int i = y * w + x, j = (y - y0) * bw + x - x0;
                    if (label[i] == p && (argb[i] >>> 24) >= threshold) {
                        seen[j] = true;
                        known[j] = !nearLine[j];
                        rgb[j] = argb[i] & 0xFFFFFF;
                    }
                    wanted[j] = hp.get(i);
                }
            }
            fill.fill(rgb, seen, known, wanted, bw, bh);
            for (int i = hp.nextSetBit(0); i >= 0; i = hp.nextSetBit(i + 1)) {
                int j = (i / w - y0) * bw + i % w - x0;
                t[j] = (argb[i] & 0xFF000000) | rgb[j];
                hid[p].set(j);
                if (between.get(i)) {
                    crotch[p].set(j);
                }
            }
            HiddenOutline.draw(t, hid[p], x0, y0, bw, bh, label, argb, w, groups, (short) p, maxAlpha);
        }
        return new PartLayers(w, h, texBox, tex, hid, sibling, crotch, legs);
    }

    /** Per part the box {x0, y0, x1, y1} (inclusive) of its own pixels, null for an empty part. */
    private static int[][] boxes(short[] label, int w, int h, int n) {
        int[][] box = new int[n][];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int l = label[y * w + x];
                if (l < 0) {
                    continue;
                }
                int[] b = box[l];
                if (b == null) {
                    box[l] = new int[]{x, y, x, y};
                } else {
                    b[0] = Math.min(b[0], x);
                    b[2] = Math.max(b[2], x);
                    b[3] = y;
                }
            }
        }
        return box;
    }

    /** True for a pixel on a drawn line: a colour step of at least {@link PartMapper#INK_EDGE} to a 4-neighbour. */
    private static boolean onLine(int[] argb, int w, int h, int x, int y) {
        int c = argb[y * w + x];
        return (x > 0 && PartMapper.colourStep(c, argb[y * w + x - 1]) >= PartMapper.INK_EDGE)
                || (x < w - 1 && PartMapper.colourStep(c, argb[y * w + x + 1]) >= PartMapper.INK_EDGE)
                || (y > 0 && PartMapper.colourStep(c, argb[(y - 1) * w + x]) >= PartMapper.INK_EDGE)
                || (y < h - 1 && PartMapper.colourStep(c, argb[(y + 1) * w + x]) >= PartMapper.INK_EDGE);
    }

    static boolean coverable(int i, short p, short[] label, PartGroups groups, int maxAlpha, int[] argb) {
        int l = label[i];
        return l >= 0 && l != p && groups.drawRank(l) > groups.drawRank(p) && (argb[i] >>> 24) == maxAlpha;
    }

    /** Marks the coverable pixels inside part p's convex hull. */
    private static void hull(short[] label, int w, short p, int[] box, PartGroups groups, int maxAlpha, int[] argb, BitSet out) {
        List<double[]> pts = new ArrayList<>();
        for (int y = box[1]; y <= box[3]; y++) {
            int lo = -1, hi = -1;
            for (int x = box[0]; x <= box[2]; x++) {
                if (label[y * w + x] == p) {
                    if (lo < 0) {
                        lo = x;
                    }
                    hi = x;
                }
            }
            if (lo >= 0) {
                pts.add(new double[]{lo, y});
                pts.add(new double[]{lo, y + 1});
                pts.add(new double[]{hi + 1, y});
                pts.add(new double[]{hi + 1, y + 1});
            }
        }
        double[][] hull = convexHull(pts);
        if (hull.length < 3) {
            return;
        }
        int bw = box[2] - box[0] + 1, bh = box[3] - box[1] + 1;
        int[] rowLo = new int[bh], rowHi = new int[bh], colLo = new int[bw], colHi = new int[bw];
        Arrays.fill(rowLo, Integer.MAX_VALUE);
        Arrays.fill(rowHi, Integer.MIN_VALUE);
        Arrays.fill(colLo, Integer.MAX_VALUE);
        Arrays.fill(colHi, Integer.MIN_VALUE);
        for (int y = box[1]; y <= box[3]; y++) {
            for (int x = box[0]; x <= box[2]; x++) {
                if (label[y * w + x] == p) {
                    rowLo[y - box[1]] = Math.min(rowLo[y - box[1]], x);
                    rowHi[y - box[1]] = Math.max(rowHi[y - box[1]], x);
                    colLo[x - box[0]] = Math.min(colLo[x - box[0]], y);
                    colHi[x - box[0]] = Math.max(colHi[x - box[0]], y);
                }
            }
        }
        for (int y = box[1]; y <= box[3]; y++) {
            double cy = y + 0.5, xl = Double.POSITIVE_INFINITY, xr = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < hull.length; k++) {
                double[] a = hull[k], b = hull[(k + 1) % hull.length];
                if ((a[1] <= cy && b[1] >= cy) || (b[1] <= cy && a[1] >= cy)) {
                    double x = a[1] == b[1] ? Math.min(a[0], b[0]) : a[0] + (cy - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                    double x2 = a[1] == b[1] ? Math.max(a[0], b[0]) : x;
                    xl = Math.min(xl, x);
                    xr = Math.max(xr, x2);
                }
            }
            int from = Math.max(box[0], (int) Math.ceil(xl - 0.5)), to = Math.min(box[2], (int) Math.floor(xr - 0.5));
            for (int x = from; x <= to; x++) {
                int i = y * w + x;
                // only a notch the part runs round (own pixels on both sides along the row or the
                // column: the torso above and below an arm along its side), not a corner of the hull
                // that sticks out (a shoulder cut wider than the side below would hang past that side
                // as a spike once the arm is raised)
                boolean enclosed = (rowLo[y - box[1]] < x && x < rowHi[y - box[1]]) || (colLo[x - box[0]] < y && y < colHi[x - box[0]]);
                if (enclosed && coverable(i, p, label, groups, maxAlpha, argb)) {
                    out.set(i);
                }
            }
        }
    }

    /**
     * Marks the coverable pixels nearer to part p than to the picture's background, and no farther
     * from p than its half width: where a part in front lies over p's side, p is taken to continue
     * under its near half.
     */
    private static void nearer(short[] label, int w, int h, short p, int[] box, PartGroups groups, int maxAlpha, int[] argb,
                               int[] toClear, int reachMax, BitSet out) {
        int m = reachMax / Chamfer.UNIT + 2;
        int mx0 = Math.max(0, box[0] - m), my0 = Math.max(0, box[1] - m);
        int mx1 = Math.min(w - 1, box[2] + m), my1 = Math.min(h - 1, box[3] + m);
        // the distance transform runs over the box of the part and the coverable pixels within reach
        // (exact there: a box holding every site and query point holds the straight paths between them)
        int x0 = box[0], y0 = box[1], x1 = box[2], y1 = box[3];
        boolean any = false;
        for (int y = my0; y <= my1; y++) {
            for (int x = mx0; x <= mx1; x++) {
                if (coverable(y * w + x, p, label, groups, maxAlpha, argb)) {
                    any = true;
                    x0 = Math.min(x0, x);
                    x1 = Math.max(x1, x);
                    y0 = Math.min(y0, y);
                    y1 = Math.max(y1, y);
                }
            }
        }
        if (!any) {
            return;
        }
        int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
        boolean[] site = new boolean[bw * bh], other = new boolean[bw * bh];
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                site[(y - y0) * bw + x - x0] = label[y * w + x] == p;
                other[(y - y0) * bw + x - x0] = label[y * w + x] != p;
            }
        }
        int[] toPart = Chamfer.distance(bw, bh, site), inside = Chamfer.distance(bw, bh, other);
        // p reaches under a part in front at most as far as its own half width: a forearm beside a
        // hand laid on the coat does not continue under the whole hand, the coat behind both does
        int halfWidth = 0;
        for (int j = 0; j < inside.length; j++) {
            halfWidth = site[j] ? Math.max(halfWidth, inside[j]) : halfWidth;
        }
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                int i = y * w + x, j = (y - y0) * bw + x - x0;
                if (toPart[j] <= Math.min(toClear[i], halfWidth) + 2 * Chamfer.UNIT && coverable(i, p, label, groups, maxAlpha, argb)) {
                    out.set(i);
                }
            }
        }
    }

    /** Marks the coverable pixels within {@link #RING} pixels (chessboard) of part p's own pixels. */
    private static void ring(short[] label, int w, int h, short p, int[] box, PartGroups groups, int maxAlpha, int[] argb, BitSet out) {
        for (int y = Math.max(0, box[1] - RING); y <= Math.min(h - 1, box[3] + RING); y++) {
            for (int x = Math.max(0, box[0] - RING); x <= Math.min(w - 1, box[2] + RING); x++) {
                int i = y * w + x;
                if (!coverable(i, p, label, groups, maxAlpha, argb) || out.get(i)) {
                    continue;
                }
                search:
                for (int dy = -RING; dy <= RING; dy++) {
                    int yy = y + dy;
                    if (yy < 0 || yy >= h) {
                        continue;
                    }
                    for (int dx = -RING; dx <= RING; dx++) {
                        int xx = x + dx;
                        if (xx >= 0 && xx < w && label[yy * w + xx] == p) {
                            out.set(i);
                            break search;
                        }
                    }
                }
            }
        }
    }

    /** Andrew's monotone chain; counter-clockwise in y-down coordinates does not matter here. */
    static double[][] convexHull(List<double[]> points) {
        double[][] p = points.toArray(new double[0][]);
        Arrays.sort(p, (a, b) -> a[0] != b[0] ? Double.compare(a[0], b[0]) : Double.compare(a[1], b[1]));
        int n = p.length;
        if (n < 3) {
            return p;
        }
        double[][] hull = new double[2 * n][];
        int k = 0;
        for (int i = 0; i < n; i++) {
            while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) {
                k--;
            }
            hull[k++] = p[i];
        }
        for (int i = n - 2, t = k + 1; i >= 0; i--) {
            while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) {
                k--;
            }
            hull[k++] = p[i];
        }
        return Arrays.copyOf(hull, k - 1);
    }

    private static double cross(double[] o, double[] a, double[] b) {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Left edge of part p's texture box, in picture pixels. */
    public int boxX(int p) {
        return boxes[p][0];
    }

    /** Top edge of part p's texture box, in picture pixels. */
    public int boxY(int p) {
        return boxes[p][1];
    }

    /** Width of part p's texture box in pixels (0 for a part with no pixel). */
    public int boxWidth(int p) {
        return boxes[p][2];
    }

    /** Height of part p's texture box in pixels (0 for a part with no pixel). */
    public int boxHeight(int p) {
        return boxes[p][3];
    }

    /**
     * Part p's texture over its box (the box of its own and its hidden pixels), straight ARGB row by
     * row, {@code boxWidth(p) * boxHeight(p)} values; transparent outside the box. Shared, do not modify.
     */
    public int[] texture(int p) {
        return textures[p];
    }

    /** Part p's texture at picture pixel (x, y): its own or filled colour, 0 (transparent) where it shows nothing. */
    public int pixel(int p, int x, int y) {
        int[] b = boxes[p];
        int bx = x - b[0], by = y - b[1];
        return bx < 0 || by < 0 || bx >= b[2] || by >= b[3] ? 0 : textures[p][by * b[2] + bx];
    }

    /**
     * The pixels part p shows that the picture gave to parts in front of it (filled by inpainting),
     * indexed as {@link #texture(int)}: picture pixel (x, y) is bit {@code (y - boxY(p)) * boxWidth(p)
     * + x - boxX(p)}. Shared, do not modify.
     */
    public BitSet hidden(int p) {
        return hidden[p];
    }

    /** The legs drawn as one piece down to their crotch line (a skirt), whose weights {@link PartedCharacter} blends in. */
    JoinedLegs legs() {
        return legs;
    }

    /** The sibling part p continues under between the legs ({@link Crotch}), -1 for none. */
    public int crotchSibling(int p) {
        return crotchSibling[p];
    }

    /** Whether picture pixel (x, y) is one part p continues under its {@link #crotchSibling} (a hidden pixel, filled). */
    public boolean isCrotch(int p, int x, int y) {
        int[] b = boxes[p];
        int bx = x - b[0], by = y - b[1];
        return bx >= 0 && by >= 0 && bx < b[2] && by < b[3] && crotch[p].get(by * b[2] + bx);
    }

    /** Whether part p shows picture pixel (x, y) filled, under a part in front of it. */
    public boolean isHidden(int p, int x, int y) {
        int[] b = boxes[p];
        int bx = x - b[0], by = y - b[1];
        return bx >= 0 && by >= 0 && bx < b[2] && by < b[3] && hidden[p].get(by * b[2] + bx);
    }
}
