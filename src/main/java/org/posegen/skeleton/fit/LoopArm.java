package org.posegen.skeleton.fit;

/**
 * The wrist and hand tip of an arm making a loop with the body (a hand on the hip): the wrist where
 * the arm rejoins the body, a quarter of the forearm's width on from the middle of its
 * cross-section through the lowest point of the hole; the hand's tip a hand's length (6% of the
 * height) further on, over the body the hand lies on. Cell coordinates of one {@link WorkMask};
 * static.
 */
final class LoopArm {
    private LoopArm() {
    }

    /**
     * The wrist and the tip (x, y each) of the arm from {@code elbow} whose path ends at {@code end},
     * near one of the holes' lowest points {@code loopEnds} (the cuts that opened the loops).
     */
    static double[][] wristAndTip(WorkMask m, java.util.List<double[]> loopEnds, double[] elbow, double[] end, double r, double height) {
        double[] hole = end;
        for (double[] p : loopEnds) {
            if (Math.hypot(p[0] - hole[0], p[1] - hole[1]) < 0.1 * height) {
                hole = p;
            }
        }
        // the hole's lowest point is on the forearm's upper edge: the wrist is the middle of the
        // forearm's cross-section there, between the hole and the outline below it
        double dx = hole[0] - elbow[0], dy = hole[1] - elbow[1], len = Math.max(1e-9, Math.hypot(dx, dy));
        double nx = -dy / len, ny = dx / len;
        if (ny < 0) {
            nx = -nx;
            ny = -ny;
        }
        double[] start = {hole[0] + 0.5 * nx, hole[1] + 0.5 * ny};
        double across = CentreLine.edge(m, start, nx, ny, 4 * r + 2);
        double half = Double.isNaN(across) ? r : 0.5 * (across + 0.5);
        double[] c = {hole[0] + half * nx, hole[1] + half * ny};
        dx = c[0] - elbow[0];
        dy = c[1] - elbow[1];
        len = Math.max(1e-9, Math.hypot(dx, dy));
        double[] w = {c[0] + 0.5 * half * dx / len, c[1] + 0.5 * half * dy / len}; // a little on, where the hand begins
        return new double[][]{w, {w[0] + 0.06 * height * dx / len, w[1] + 0.06 * height * dy / len}};
    }
}
