package org.posegen.skeleton.fit;

/**
 * The head on the spine's medial path, in cell coordinates: its widest point is its centre, the
 * neck is the deepest narrowing below it, the chin one head radius down the head's axis (from the
 * middle of the shoulders through the centre) but not below the neck, and the top of the head is
 * the outline point farthest up that axis within a head's width of it (hair and hats included).
 *
 * @param chin           the chin (the neck bone's end)
 * @param top            the top of the head
 * @param chinConfidence how clearly a neck narrowing shows the chin, 0..1
 * @param topConfidence  0..1
 */
record Head(double[] chin, double[] top, double chinConfidence, double topConfidence) {
    /**
     * Places the head on the spine path (from the top of the head down, {@code armsPart} cells to
     * where the arms part) given the middle of the shoulders.
     */
    static Head place(WorkMask m, Trace spine, int armsPart, double[] shoulders) {
        int n = Math.max(2, Math.min(spine.size(), armsPart + 1));
        double[] left = new double[n], right = new double[n];
        for (int i = 0; i < n; i++) {
            left[i] = Math.max(i > 0 ? left[i - 1] : 0, spine.r[i]);
        }
        for (int i = n - 1; i >= 0; i--) {
            right[i] = Math.max(i < n - 1 ? right[i + 1] : 0, spine.r[i]);
        }
        double depth = -1;
        for (int i = 0; i < n; i++) {
            depth = Math.max(depth, Math.min(left[i], right[i]) - spine.r[i]);
        }
        // the middle of the deepest narrowing and of the widest stretch above it (plateaus of whole
        // cells, so their middles, not their first cells, move smoothly with the picture's scale)
        double neckArc = 0, count = 0;
        int lastNeck = 0;
        for (int i = 0; i < n; i++) {
            if (Math.min(left[i], right[i]) - spine.r[i] >= depth - 0.25) {
                neckArc += spine.s[i];
                count++;
                lastNeck = i;
            }
        }
        neckArc /= count;
        double radius = 0;
        for (int i = 0; i <= lastNeck; i++) {
            radius = Math.max(radius, spine.r[i]);
        }
        double centreArc = 0;
        count = 0;
        for (int i = 0; i <= lastNeck && spine.s[i] <= neckArc; i++) {
            if (spine.r[i] >= radius - 0.5) {
                centreArc += spine.s[i];
                count++;
            }
        }
        centreArc = count == 0 ? 0 : centreArc / count;
        double[] c = spine.pointAt(centreArc);
        // the head's axis: from the middle of the shoulders through the head's centre (a long base, so steady)
        double[] toward = shoulders;
        double dx = c[0] - toward[0], dy = c[1] - toward[1], len = Math.hypot(dx, dy);
        if (len < 1e-6) {
            dx = 0;
            dy = -1;
        } else {
            dx /= len;
            dy /= len;
        }
        // the chin: one head radius down the head's axis, but not below the narrowest point of the neck
        double down = neckArc > centreArc ? Math.min(radius, neckArc - centreArc) : radius;
        double[] chin = {c[0] - dx * down, c[1] - dy * down};
        // on the head itself, where a pictogram's head floats above the body
        for (double back = 0; back < down && CentreLine.coverage(m, chin[0], chin[1]) < 0.5; back += 0.25) {
            chin = new double[]{c[0] - dx * (down - back), c[1] - dy * (down - back)};
        }
        double[] top = top(m, c, dx, dy, radius);
        return new Head(chin, top, Placement.clamp(0.3 + 2 * depth / Math.max(1, radius)), 0.85);
    }

    /**
     * The top of the head: the outline point farthest up the head's axis within a head's width of
     * it (hair and hats included), as the middle of the cells within one cell of the farthest, so
     * a flat top gives its middle.
     */
    private static double[] top(WorkMask m, double[] c, double ux, double uy, double radius) {
        double[] ray = ray(m, c, ux, uy);
        double reach = Math.hypot(ray[0] - c[0], ray[1] - c[1]) + 2 * radius;
        int x0 = (int) Math.max(0, c[0] - reach), x1 = (int) Math.min(m.w - 1, c[0] + reach);
        int y0 = (int) Math.max(0, c[1] - reach), y1 = (int) Math.min(m.h - 1, c[1] + reach);
        double max = -Double.MAX_VALUE;
        for (int pass = 0; pass < 2; pass++) {
            double sx = 0, sy = 0, n = 0;
            for (int y = y0; y <= y1; y++) {
                for (int x = x0; x <= x1; x++) {
                    if (!m.in[y * m.w + x]) {
                        continue;
                    }
                    double vx = x + 0.5 - c[0], vy = y + 0.5 - c[1];
                    double along = vx * ux + vy * uy, across = Math.abs(vx * uy - vy * ux);
                    if (across > 1.2 * radius) {
                        continue;
                    }
                    if (pass == 0) {
                        max = Math.max(max, along);
                    } else if (along > max - 1.5) {
                        double wt = 1 - (max - along) / 1.5;
                        sx += wt * (x + 0.5);
                        sy += wt * (y + 0.5);
                        n += wt;
                    }
                }
            }
            if (pass == 1 && n > 0) {
                // carried along the axis to where the outline crosses, between cells
                double[] q = {sx / n - 2 * ux, sy / n - 2 * uy};
                double out = CentreLine.coverage(m, q[0], q[1]) >= 0.5 ? CentreLine.edge(m, q, ux, uy, 4) : Double.NaN;
                return Double.isNaN(out) ? new double[]{sx / n + 0.5 * ux, sy / n + 0.5 * uy}
                        : new double[]{q[0] + out * ux, q[1] + out * uy};
            }
        }
        return ray;
    }

    /** The last inside point going from {@code c} along (dx, dy), on the outline. */
    private static double[] ray(WorkMask m, double[] c, double dx, double dy) {
        double x = c[0], y = c[1];
        double step = 0.25;
        while (true) {
            double nx = x + dx * step, ny = y + dy * step;
            int ix = (int) Math.floor(nx), iy = (int) Math.floor(ny);
            if (ix < 0 || iy < 0 || ix >= m.w || iy >= m.h || !m.in[iy * m.w + ix]) {
                return new double[]{x, y};
            }
            x = nx;
            y = ny;
        }
    }
}
