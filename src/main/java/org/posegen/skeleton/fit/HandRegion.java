package org.posegen.skeleton.fit;

import java.util.ArrayDeque;

/**
 * A hand drawn over the body beyond the end of a forearm's sleeve: the region of the picture closed
 * by drawn lines (and the outline) that starts just past the cuff. It is found by filling, on a
 * grid of half cells, what is neither ink nor outside the silhouette from a point past the cuff,
 * within a disc a little larger than a hand; a fill that reaches the disc's rim is the body under
 * the hand, not a hand. Its wrist is the middle of its part nearest the elbow, its tip its point
 * farthest from the elbow. Cell coordinates of one {@link WorkMask}; static.
 */
final class HandRegion {
    /** A hand fits in a disc of this radius around where it leaves the sleeve, as a fraction of the height. */
    static final double REACH = 0.13;
    /** A region smaller than a disc of this radius (fraction of the height) is a button or a nail, not a hand. */
    static final double SMALLEST = 0.015;

    private HandRegion() {
    }

    /**
     * The wrist and tip (x, y each) of the hand whose region holds {@code seed}, seen from
     * {@code elbow}, or null when the region there is not closed within a hand's reach or too small.
     */
    static double[][] at(WorkMask m, Ink ink, double[] seed, double[] elbow, double height) {
        double step = 0.5, reach = REACH * height;
        int n = (int) Math.ceil(2 * reach / step) + 1;
        double x0 = seed[0] - reach, y0 = seed[1] - reach;
        boolean[] seen = new boolean[n * n];
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        int s = index(seed[0], seed[1], x0, y0, step, n);
        if (s < 0 || !open(m, ink, seed[0], seed[1])) {
            return null;
        }
        queue.add(s);
        seen[s] = true;
        java.util.List<double[]> region = new java.util.ArrayList<>();
        double near = Double.MAX_VALUE, far = -1;
        double[] tip = null;
        while (!queue.isEmpty()) {
            int c = queue.poll();
            double x = x0 + (c % n) * step, y = y0 + (c / n) * step;
            if (Math.hypot(x - seed[0], y - seed[1]) >= reach) {
                return null; // not closed: the body under the hand
            }
            double d = Math.hypot(x - elbow[0], y - elbow[1]);
            region.add(new double[]{x, y, d});
            near = Math.min(near, d);
            if (d > far) {
                far = d;
                tip = new double[]{x, y};
            }
            int cx = c % n, cy = c / n;
            int[][] next = {{cx + 1, cy}, {cx - 1, cy}, {cx, cy + 1}, {cx, cy - 1}};
            for (int[] q : next) {
                if (q[0] < 0 || q[1] < 0 || q[0] >= n || q[1] >= n || seen[q[1] * n + q[0]]) {
                    continue;
                }
                seen[q[1] * n + q[0]] = true;
                if (open(m, ink, x0 + q[0] * step, y0 + q[1] * step)) {
                    queue.add(q[1] * n + q[0]);
                }
            }
        }
        double area = region.size() * step * step, least = SMALLEST * height;
        if (area < Math.PI * least * least) {
            return null;
        }
        double base = near + 0.25 * (far - near), wx = 0, wy = 0, k = 0;
        for (double[] p : region) {
            if (p[2] <= base) {
                wx += p[0];
                wy += p[1];
                k++;
            }
        }
        return new double[][]{{wx / k, wy / k}, tip};
    }

    private static boolean open(WorkMask m, Ink ink, double x, double y) {
        return CentreLine.coverage(m, x, y) >= 0.5 && ink.at(x, y) < ArmOverBody.LINE;
    }

    private static int index(double x, double y, double x0, double y0, double step, int n) {
        int cx = (int) Math.round((x - x0) / step), cy = (int) Math.round((y - y0) / step);
        return cx < 0 || cy < 0 || cx >= n || cy >= n ? -1 : cy * n + cx;
    }
}
