package org.posegen.parts;

import java.util.ArrayList;
import java.util.List;

import org.posegen.math.Geometry;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;

/**
 * The torso's core: the cells that belong to the body part whatever colours and lines they show,
 * because they lie between its joints, away from every limb. They are the opaque cells inside the
 * convex hull of the body part's bone ends (on a biped: the pelvis, the shoulders, the hips and the
 * base of the neck) shrunk by {@link #SHRINK} towards its centre, farther from every bone of another
 * part than that part's half width ({@link LimbReach#narrowHalfWidth}) plus twice
 * {@link #MARGIN_FRACTION} of the rig's diagonal (clear of the limb's outline, which the limb in
 * front takes). Seeded as the torso from the start, they keep a sleeve of the shirt's
 * colour from spreading over the chest past a line that is fainter than the buttons', and a leg from
 * climbing over the belt. A body part with fewer than three distinct bone ends has no core. The
 * body part's own bones seed it only farther than such a part's drawn half width plus the margin from
 * the bones of parts that hang off a limb ({@link #awayFromLimbs}): a hand or a forearm laid over the
 * spine stays the arm's. Lengths in picture pixels; immutable, computed on the calling thread.
 */
final class TorsoCore {
    /** The hull is shrunk by this fraction of each point's distance to its centre. */
    static final double SHRINK = 0.2;
    /** The core keeps this fraction of the rig's diagonal clear of every limb, beyond the limb's half width. */
    static final double MARGIN_FRACTION = 0.01;

    private final List<double[]> farLimbs; // {ax, ay, bx, by, clearance} of the parts hanging off a limb
    private final boolean[] cells;

    private TorsoCore(List<double[]> farLimbs, boolean[] cells) {
        this.farLimbs = farLimbs;
        this.cells = cells;
    }

    /** Per padded cell of the grid, true in the core; shared, do not modify. */
    boolean[] cells() {
        return cells;
    }

    /** True when picture point (x, y) is farther from every bone of a part hanging off a limb than that part's clearance. */
    boolean awayFromLimbs(double x, double y) {
        return clear(farLimbs, x, y);
    }

    /** The core of {@code groups}' body part over grid {@code g}. */
    static TorsoCore of(PartGrid g, PartGroups groups, LimbReach reach, double[] seg) {
        SkeletonData rig = groups.rig();
        boolean[] core = new boolean[g.opaque.length];
        double[] box = rig.bounds();
        double margin = MARGIN_FRACTION * Math.hypot(box[2] - box[0], box[3] - box[1]);
        List<double[]> limbs = new ArrayList<>(), farLimbs = new ArrayList<>();
        for (int b = 0; b < rig.boneCount(); b++) {
            int p = groups.partOf(b);
            if (p != 0) {
                double ax = seg[4 * b], ay = seg[4 * b + 1], bx = seg[4 * b + 2], by = seg[4 * b + 3];
                limbs.add(new double[]{ax, ay, bx, by, reach.narrowHalfWidth(p) + 2 * margin});
                if (groups.parentPart(p) != 0) {
                    farLimbs.add(new double[]{ax, ay, bx, by, reach.halfWidth(p) + margin});
                }
            }
        }
        List<double[]> ends = new ArrayList<>();
        for (int b : groups.bones(0)) {
            BoneData d = rig.bone(b);
            ends.add(new double[]{d.startX(), d.startY()});
            ends.add(new double[]{d.endX(), d.endY()});
        }
        double[][] hull = PartLayers.convexHull(ends);
        if (hull.length < 3) {
            return new TorsoCore(farLimbs, core);
        }
        double mx = 0, my = 0;
        for (double[] p : hull) {
            mx += p[0] / hull.length;
            my += p[1] / hull.length;
        }
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, x1 = Double.NEGATIVE_INFINITY, y1 = x1;
        for (double[] p : hull) {
            p[0] = mx + (1 - SHRINK) * (p[0] - mx);
            p[1] = my + (1 - SHRINK) * (p[1] - my);
            x0 = Math.min(x0, p[0]);
            y0 = Math.min(y0, p[1]);
            x1 = Math.max(x1, p[0]);
            y1 = Math.max(y1, p[1]);
        }
        int f = g.factor;
        for (int cy = Math.max(0, (int) Math.floor(y0 / f)); cy <= Math.min(g.height - 1, (int) Math.floor(y1 / f)); cy++) {
            double py = (cy + 0.5) * f;
            for (int cx = Math.max(0, (int) Math.floor(x0 / f)); cx <= Math.min(g.width - 1, (int) Math.floor(x1 / f)); cx++) {
                double px = (cx + 0.5) * f;
                int i = g.index(cx, cy);
                if (g.opaque[i] && inside(hull, px, py) && clear(limbs, px, py)) {
                    core[i] = true;
                }
            }
        }
        return new TorsoCore(farLimbs, core);
    }

    /** True when (x, y) lies inside (or on) the convex polygon, whichever way round it runs. */
    private static boolean inside(double[][] hull, double x, double y) {
        int sign = 0;
        for (int k = 0; k < hull.length; k++) {
            double[] a = hull[k], b = hull[(k + 1) % hull.length];
            double c = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
            int s = c > 0 ? 1 : c < 0 ? -1 : 0;
            if (s != 0) {
                if (sign != 0 && s != sign) {
                    return false;
                }
                sign = s;
            }
        }
        return true;
    }

    private static boolean clear(List<double[]> limbs, double x, double y) {
        for (double[] l : limbs) {
            if (Geometry.pointSegmentDistanceSq(x, y, l[0], l[1], l[2], l[3]) < l[4] * l[4]) {
                return false;
            }
        }
        return true;
    }
}
