package org.posegen.skeleton.fit;

/**
 * Where the limbs join the body, in cell coordinates of one {@link WorkMask}: each root joint (the
 * shoulders, then the hips) sits one limb half width back inside from where the limb's path leaves
 * the torso; a shoulder no deeper than a half width below the top of the shoulder; a hip no lower
 * than a half width above the top of the gap between the legs, and over the middle of its leg
 * below there when the torso reaches that low. The same rule runs on two kinds of exit: the
 * whole-cell one, which the decisions about cuts compare, and the one between cells
 * ({@link TorsoExit}), which places the joints.
 */
final class Roots {
    /** The root points (x, y), limbs in the order left arm, right arm, left leg, right leg (null for a missing limb). */
    final double[][] at = new double[4][];
    /** The arc length of each root along its limb's path. */
    final double[] arc = new double[4];
    /**
     * How far each shoulder was moved up to one arm half width below the top of the shoulder, in
     * arm half widths (0 for the legs): an arm hanging against the side leaves the torso low, and
     * its shoulder's height then comes from the outline above, not from where the arm leaves.
     */
    final double[] raised = new double[4];

    /**
     * @param exits        the arc length where each limb's path leaves the torso
     * @param outsideTorso the limbs whose path never runs through the torso
     * @param crotch       the top of the gap between the legs, or NaN
     */
    Roots(WorkMask m, Trace[] limbs, double[] exits, boolean[] outsideTorso, double[] rLimb, double crotch) {
        for (int i = 0; i < 4; i++) {
            Trace t = limbs[i];
            if (t == null) {
                continue;
            }
            arc[i] = Math.max(0, exits[i] - rLimb[i]);
            at[i] = t.pointAt(arc[i]);
            if (i < 2) {
                double y = at[i][1];
                at[i] = BodyShape.underShoulderTop(m, at[i], rLimb[i]);
                raised[i] = (y - at[i][1]) / Math.max(1e-9, rLimb[i]);
            }
        }
        for (int i = 2; i < 4 && !Double.isNaN(crotch); i++) {
            // a hip sits one leg half width above the top of the gap between the legs (trousers or a
            // skirt wider than the torso can make the torso reach further down), then over the middle
            // of the leg below the crotch (a leg path that never ran through the torso starts at the
            // crotch's middle); a root near that height moves there in part, so it moves smoothly
            double want = Math.min(at[i][1], crotch - rLimb[i]);
            double u = outsideTorso[i] ? 1 : smooth((at[i][1] - (crotch - rLimb[i])) / rLimb[i] + 0.5);
            double[] below = BodyShape.pointAtHeight(limbs[i], crotch + rLimb[i]);
            if (u > 0 && below != null) {
                int k = limbs[i].indexAt(arc[i]);
                while (k > 0 && limbs[i].y[k] > want) {
                    k--;
                }
                arc[i] = u * limbs[i].s[k] + (1 - u) * arc[i];
                at[i] = new double[]{u * BodyShape.runMiddle(m, below) + (1 - u) * at[i][0], want};
            }
        }
    }

    private static double smooth(double v) {
        double t = Placement.clamp(v);
        return t * t * (3 - 2 * t);
    }
}
