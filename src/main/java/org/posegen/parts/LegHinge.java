package org.posegen.parts;

import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneData;

/**
 * The hinge at the top of a leg: the legs are the parts that leave their parent side by side
 * ({@link Crotch}: a part continues under its sibling, or a sibling under it), and above the line
 * through a leg's joint across its first bone the leg's weights pass to the bone it hangs off (the
 * hip), fully at one blend-band radius above the line and smoothly between. So the trousers' top
 * under the belt stays with the pelvis while the thigh turns below it, and the hip's outline bends
 * at the joint instead of the thigh's top corner being pulled in under the torso (or the torso's
 * hem being pulled along). A function of the position alone, so both copies of a vertex shared
 * across the joint take the same weights. Picture pixels; immutable.
 */
final class LegHinge {
    private final int[][] bones; // per leg the bones whose weights pass up
    private final int[] hip;     // per leg the bone its first bone hangs off
    private final double[] jx, jy, ux, uy, radius;

    private LegHinge(List<double[]> legs, List<int[]> bones) {
        int n = legs.size();
        this.bones = bones.toArray(new int[0][]);
        hip = new int[n];
        jx = new double[n];
        jy = new double[n];
        ux = new double[n];
        uy = new double[n];
        radius = new double[n];
        for (int k = 0; k < n; k++) {
            double[] l = legs.get(k);
            hip[k] = (int) l[0];
            jx[k] = l[1];
            jy[k] = l[2];
            ux[k] = l[3];
            uy[k] = l[4];
            radius[k] = l[5];
        }
    }

    /** The hinges of a map's legs (none when no part continues under a sibling). */
    static LegHinge of(PartMap map, PartLayers layers) {
        PartGroups groups = map.groups();
        boolean[] leg = new boolean[groups.partCount()];
        for (int p = 0; p < leg.length; p++) {
            int q = layers.crotchSibling(p);
            if (q >= 0) {
                leg[p] = true;
                leg[q] = true;
            }
        }
        List<double[]> legs = new ArrayList<>();
        List<int[]> bones = new ArrayList<>();
        for (int p = 0; p < leg.length; p++) {
            BoneData b = groups.rig().bone(groups.firstBone(p));
            double len = Math.hypot(b.endX() - b.startX(), b.endY() - b.startY());
            if (!leg[p] || b.parent() < 0 || len == 0 || !(map.bandRadius(p) > 0)) {
                continue;
            }
            legs.add(new double[]{b.parent(), b.startX(), b.startY(), (b.endX() - b.startX()) / len, (b.endY() - b.startY()) / len,
                map.bandRadius(p)});
            bones.add(groups.bones(p));
        }
        return new LegHinge(legs, bones);
    }

    /** Passes, in {@code row} (one vertex's weights by bone), the legs' weights above their joint lines at (x, y) to their hips. */
    void apply(double x, double y, double[] row) {
        for (int k = 0; k < hip.length; k++) {
            double above = -((x - jx[k]) * ux[k] + (y - jy[k]) * uy[k]) / radius[k];
            if (above <= 0) {
                continue;
            }
            double t = Math.min(1, above), f = t * t * (3 - 2 * t);
            for (int b : bones[k]) {
                row[hip[k]] += f * row[b];
                row[b] *= 1 - f;
            }
        }
    }
}
