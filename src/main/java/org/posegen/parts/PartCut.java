package org.posegen.parts;

/**
 * The cut tool: a stroke drawn where two parts should meet separates them there. The two parts are
 * the two with the most pixels near the stroke (within {@code radius}, picture pixels). Near the
 * stroke every pixel of the two goes to the part of its side: the stroke's two sides are told by the
 * nearest stroke segment, and each side takes the part that holds more of it, the other part the
 * other side. Only pixels along the stroke change (none beyond its ends); pieces of either part cut
 * off from it afterwards go to the part that borders them most ({@link PartCleanup}).
 */
public final class PartCut {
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
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (int k = 0; k < stroke.length; k += 2) {
            minX = Math.min(minX, stroke[k]);
            maxX = Math.max(maxX, stroke[k]);
            minY = Math.min(minY, stroke[k + 1]);
            maxY = Math.max(maxY, stroke[k + 1]);
        }
        int x0 = Math.max(0, (int) Math.floor(minX - radius)), x1 = Math.min(width - 1, (int) Math.ceil(maxX + radius));
        int y0 = Math.max(0, (int) Math.floor(minY - radius)), y1 = Math.min(height - 1, (int) Math.ceil(maxY + radius));
        if (x0 > x1 || y0 > y1) {
            return 0;
        }
        int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
        byte[] side = new byte[bw * bh]; // 0: not near the stroke, 1 / 2: its two sides
        int[] count = new int[2 * partCount];
        int segments = stroke.length / 2 - 1;
        for (int py = y0; py <= y1; py++) {
            for (int px = x0; px <= x1; px++) {
                int l = labels[py * width + px];
                if (l < 0) {
                    continue;
                }
                int s = sideOf(stroke, segments, px + 0.5, py + 0.5, radius);
                if (s > 0) {
                    side[(py - y0) * bw + px - x0] = (byte) s;
                    count[2 * l + s - 1]++;
                }
            }
        }
        int a = -1, b = -1;
        for (int p = 0; p < partCount; p++) {
            int n = count[2 * p] + count[2 * p + 1];
            if (n == 0) {
                continue;
            }
            if (a < 0 || n > count[2 * a] + count[2 * a + 1]) {
                b = a;
                a = p;
            } else if (b < 0 || n > count[2 * b] + count[2 * b + 1]) {
                b = p;
            }
        }
        if (b < 0) {
            return 0;
        }
        // a on side 1 when a holds more of side 1 than of side 2 relative to b, else the other way round
        boolean aOnFirst = count[2 * a] - count[2 * a + 1] >= count[2 * b] - count[2 * b + 1];
        short first = (short) (aOnFirst ? a : b), second = (short) (aOnFirst ? b : a);
        short[] before = labels.clone();
        for (int py = y0; py <= y1; py++) {
            for (int px = x0; px <= x1; px++) {
                int s = side[(py - y0) * bw + px - x0];
                int i = py * width + px;
                if (s > 0 && (labels[i] == a || labels[i] == b)) {
                    labels[i] = s == 1 ? first : second;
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

    /**
     * The side (1 or 2) of the stroke the point lies on, by the cross product with its nearest
     * segment, or 0 when it is farther than {@code radius} or beyond the stroke's ends.
     */
    private static int sideOf(float[] s, int segments, double x, double y, double radius) {
        double best = radius * radius;
        int side = 0;
        for (int k = 0; k < segments; k++) {
            double ax = s[2 * k], ay = s[2 * k + 1], bx = s[2 * k + 2], by = s[2 * k + 3];
            double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
            double t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0;
            if ((k == 0 && t < 0) || (k == segments - 1 && t > 1)) {
                continue; // beyond the stroke's ends
            }
            t = Math.max(0, Math.min(1, t));
            double ex = x - (ax + t * dx), ey = y - (ay + t * dy), d2 = ex * ex + ey * ey;
            if (d2 <= best) {
                best = d2;
                double cross = dx * (y - ay) - dy * (x - ax);
                side = cross >= 0 ? 1 : 2;
            }
        }
        return side;
    }
}
