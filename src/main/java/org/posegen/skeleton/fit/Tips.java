package org.posegen.skeleton.fit;

/** The tip of a hand or a foot, in cell coordinates of one {@link WorkMask}. */
final class Tips {
    private Tips() {
    }

    /**
     * A hand's or foot's tip: its outline point farthest from the wrist or ankle. The cells near the
     * path's end within one cell of the largest distance are averaged (on a round end the single
     * farthest cell slides along the curve with every pixel of anti-aliasing), then the point is
     * carried half a cell out to the outline.
     */
    static double[] farthestFrom(WorkMask m, double height, double[] from, Trace t, double sT) {
        double[] end = t.pointAt(sT);
        double rEnd = 0;
        for (int i = t.indexAt(sT - 0.1 * height); i < t.size(); i++) {
            rEnd = Math.max(rEnd, t.r[i]);
        }
        double radius = 2 * rEnd + 2;
        // the cells of this hand or foot: connected to the path's end within a disc around it
        int start = t.cells[t.size() - 1];
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        java.util.HashSet<Integer> seen = new java.util.HashSet<>();
        queue.add(start);
        seen.add(start);
        double max = -1;
        java.util.List<Integer> cells = new java.util.ArrayList<>();
        double ux = end[0] - from[0], uy = end[1] - from[1], ul = Math.max(1e-9, Math.hypot(ux, uy));
        while (!queue.isEmpty()) {
            int c = queue.poll();
            int cx = c % m.w, cy = c / m.w;
            double vx = cx + 0.5 - from[0], vy = cy + 0.5 - from[1], vl = Math.hypot(vx, vy);
            if (vx * ux + vy * uy >= 0.5 * vl * ul) { // ahead of the wrist or ankle, within 60 degrees of the path's end
                cells.add(c);
                max = Math.max(max, vl);
            }
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    int x = cx + dx, y = cy + dy;
                    if (x < 0 || y < 0 || x >= m.w || y >= m.h || !m.in[y * m.w + x]
                            || Math.hypot(x + 0.5 - end[0], y + 0.5 - end[1]) > radius) {
                        continue;
                    }
                    if (seen.add(y * m.w + x)) {
                        queue.add(y * m.w + x);
                    }
                }
            }
        }
        double sx = 0, sy = 0, n = 0;
        if (cells.isEmpty()) {
            return end;
        }
        for (int c : cells) {
            double x = c % m.w + 0.5, y = c / m.w + 0.5;
            double wt = 1 - (max - Math.hypot(x - from[0], y - from[1])) / 1.5; // fading out, so no cell jumps in or out
            if (wt > 0) {
                sx += wt * x;
                sy += wt * y;
                n += wt;
            }
        }
        double px = sx / n, py = sy / n, dx = px - from[0], dy = py - from[1], len = Math.max(1e-9, Math.hypot(dx, dy));
        return new double[]{px + 0.5 * dx / len, py + 0.5 * dy / len};
    }
}
