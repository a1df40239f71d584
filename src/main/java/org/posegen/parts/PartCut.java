package org.posegen.parts;

import org.posegen.math.Bounds;

/**
 * The cut tool: a stroke drawn where two parts should meet separates them there. The two parts are
 * the two with the most pixels near the stroke (within {@code radius}, picture pixels, and not
 * beyond its ends). Those pixels of the two are given again by growing both parts from their pixels
 * just outside that band, one pixel step at a time, without crossing the stroke (the pixels within
 * a pixel of it): each side of the stroke takes the part that reaches it first, so the new boundary
 * runs along the stroke where it crosses the two parts and fades into the old one at its ends.
 * Pieces of either part cut off from it afterwards go to the part that borders them most
 * ({@link PartCleanup}).
 */
public final class PartCut {
    /** Pixels whose centre is this close to the stroke are the wall the parts do not grow across. */
    static final double WALL = 1.0;

    private PartCut() {
    }

    /**
     * Cuts along the stroke.
     *
     * @param labels the labels, row by row, changed in place
     * @param stroke the stroke's points, x y in picture pixels, at least two points
     * @param radius how far from the stroke pixels change, picture pixels
     * @return how many pixels changed part (0 when fewer than two parts lie near the stroke)
     */
    public static int cut(short[] labels, int width, int height, int partCount, float[] stroke, double radius) {
        if (stroke.length < 4 || stroke.length % 2 != 0) {
            throw new IllegalArgumentException("a cut needs at least two points, got " + stroke.length + " coordinates");
        }
        if (!(radius > 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("cut radius must be positive, got " + radius);
        }
        double[] box = Bounds.of(stroke);
        double minX = box[0], minY = box[1], maxX = box[2], maxY = box[3];
        // the band's box and one pixel round it, where the parts grow back in from
        int x0 = Math.max(0, (int) Math.floor(minX - radius) - 1), x1 = Math.min(width - 1, (int) Math.ceil(maxX + radius) + 1);
        int y0 = Math.max(0, (int) Math.floor(minY - radius) - 1), y1 = Math.min(height - 1, (int) Math.ceil(maxY + radius) + 1);
        if (x0 > x1 || y0 > y1) {
            return 0;
        }
        int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
        byte[] near = new byte[bw * bh]; // 0: not near the stroke, 1: near it, 2: on it (the wall)
        int[] count = new int[partCount];
        int segments = stroke.length / 2 - 1;
        for (int py = y0; py <= y1; py++) {
            for (int px = x0; px <= x1; px++) {
                int l = labels[py * width + px];
                if (l < 0) {
                    continue;
                }
                double d = distance(stroke, segments, px + 0.5, py + 0.5);
                if (d <= radius) {
                    near[(py - y0) * bw + px - x0] = (byte) (d <= WALL ? 2 : 1);
                    count[l]++;
                }
            }
        }
        int a = -1, b = -1;
        for (int p = 0; p < partCount; p++) {
            if (count[p] == 0) {
                continue;
            }
            if (a < 0 || count[p] > count[a]) {
                b = a;
                a = p;
            } else if (b < 0 || count[p] > count[b]) {
                b = p;
            }
        }
        if (b < 0) {
            return 0;
        }
        short[] before = labels.clone();
        // the band: the two parts' pixels near the stroke, unlabelled until grown into again
        int[] queue = new int[bw * bh];
        int head = 0, tail = 0;
        boolean[] open = new boolean[bw * bh];
        for (int j = 0; j < open.length; j++) {
            int i = (j / bw + y0) * width + j % bw + x0;
            open[j] = near[j] > 0 && (labels[i] == a || labels[i] == b);
        }
        int[] dx = {1, -1, 0, 0}, dy = {0, 0, 1, -1};
        for (int j = 0; j < open.length; j++) { // seeds: the two parts' pixels next to the band, outside it
            int jx = j % bw, jy = j / bw;
            if (open[j] || near[j] == 2) {
                continue;
            }
            int l = labels[(jy + y0) * width + jx + x0];
            if (l != a && l != b) {
                continue;
            }
            for (int k = 0; k < 4; k++) {
                int nx = jx + dx[k], ny = jy + dy[k];
                if (nx >= 0 && ny >= 0 && nx < bw && ny < bh && open[ny * bw + nx] && near[ny * bw + nx] == 1) {
                    queue[tail++] = j;
                    break;
                }
            }
        }
        boolean[] done = new boolean[bw * bh];
        for (int pass = 1; pass <= 2; pass++) { // first the sides of the wall, then the wall itself
            head = 0;
            if (pass == 2) {
                tail = 0;
                for (int j = 0; j < open.length; j++) {
                    if (done[j] || (!open[j] && near[j] != 2 && insideBox(labels, width, j, bw, x0, y0, a, b))) {
                        queue[tail++] = j;
                    }
                }
            }
            while (head < tail) {
                int u = queue[head++];
                int ux = u % bw, uy = u / bw;
                short l = labels[(uy + y0) * width + ux + x0];
                for (int k = 0; k < 4; k++) {
                    int nx = ux + dx[k], ny = uy + dy[k];
                    if (nx < 0 || ny < 0 || nx >= bw || ny >= bh) {
                        continue;
                    }
                    int v = ny * bw + nx;
                    if (!open[v] || done[v] || (pass == 1 && near[v] == 2)) {
                        continue;
                    }
                    done[v] = true;
                    labels[(ny + y0) * width + nx + x0] = l;
                    queue[tail++] = v;
                }
            }
        }
        PartCleanup.keepConnected(labels, width, height, partCount);
        int changed = 0;
        for (int i = 0; i < labels.length; i++) {
            changed += labels[i] != before[i] ? 1 : 0;
        }
        return changed;
    }

    /** True when box cell j holds a pixel of part a or b. */
    private static boolean insideBox(short[] labels, int width, int j, int bw, int x0, int y0, int a, int b) {
        int l = labels[(j / bw + y0) * width + j % bw + x0];
        return l == a || l == b;
    }

    /** The distance from (x, y) to the stroke, infinite beyond its ends (where the nearest stroke point is an end). */
    private static double distance(float[] s, int segments, double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        boolean atEnd = false;
        for (int k = 0; k < segments; k++) {
            double ax = s[2 * k], ay = s[2 * k + 1], bx = s[2 * k + 2], by = s[2 * k + 3];
            double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
            double t = len2 > 0 ? ((x - ax) * ex + (y - ay) * ey) / len2 : 0;
            boolean end = (k == 0 && t < 0) || (k == segments - 1 && t > 1);
            t = Math.max(0, Math.min(1, t));
            double d = Math.hypot(x - (ax + t * ex), y - (ay + t * ey));
            if (d < best) {
                best = d;
                atEnd = end;
            }
        }
        return atEnd ? Double.POSITIVE_INFINITY : best;
    }
}
