package org.posegen.skeleton.fit;

/**
 * The wrist and hand tip of an arm making a loop with the body (a hand on the hip or the thigh):
 * the arm rejoins the body at the middle of its cross-section through the lowest point of the
 * hole. A hand the drawing shows over the body past there ({@link HandOnBody}) gives them; else
 * the wrist is a quarter of the forearm's width on from there and the tip a hand's length (6% of
 * the height) further on, over the body the hand lies on. Cell coordinates of one
 * {@link WorkMask}; static.
 */
final class LoopArm {
    private LoopArm() {
    }

    /** The wrist and the tip (x, y each), their confidences, and whether the drawing showed the hand. */
    record Hand(double[] wrist, double[] tip, double wristConfidence, double tipConfidence, boolean drawn) {
    }

    /**
     * The wrist and the tip of the arm from {@code elbow} whose path {@code t} ends at arc
     * {@code sE}, near one of the holes' lowest points {@code loopEnds} (the cuts that opened the
     * loops) of {@code m}, for an arm of half width {@code r}; the hand over the body is looked for
     * on the picture's mask before the cuts, {@code drawn}, along the forearm's path.
     */
    static Hand wristAndTip(WorkMask m, WorkMask drawn, Ink ink, java.util.List<double[]> loopEnds, Trace t, double[] elbow, double sE,
            double r, double height) {
        double[] end = t.pointAt(sE), hole = end;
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
        double[] forearm = forearm(t, elbow, sE, r);
        double from = t.arcNearest(elbow) + 0.5 * r, wide = from < sE ? 2 * t.medianSubWidth(from, sE) : 1.7 * r;
        double[][] shown = HandOnBody.find(drawn, ink, elbow, c, forearm != null ? forearm : new double[]{dx / len, dy / len}, r, wide, height);
        if (shown != null) {
            return new Hand(shown[0], shown[1], shown[2][0], shown[2][0], true);
        }
        double[] w = {c[0] + 0.5 * half * dx / len, c[1] + 0.5 * half * dy / len}; // a little on, where the hand begins
        return new Hand(w, new double[]{w[0] + 0.06 * height * dx / len, w[1] + 0.06 * height * dy / len}, 0.55, 0.35, false);
    }

    /**
     * The direction of the forearm (a unit vector towards the hand): the line fitted to its path
     * from an arm half width past the elbow to the path's end at {@code sE}, or null when that is
     * shorter than two half widths.
     */
    private static double[] forearm(Trace t, double[] elbow, double sE, double r) {
        double a = t.arcNearest(elbow) + r;
        double[] line = sE - a < 2 * r ? null : t.line(a, sE);
        if (line == null) {
            return null;
        }
        double[] p0 = t.pointAt(a), p1 = t.pointAt(sE);
        double sign = Math.signum((p1[0] - p0[0]) * line[2] + (p1[1] - p0[1]) * line[3]);
        return sign == 0 ? null : new double[]{sign * line[2], sign * line[3]};
    }
}
