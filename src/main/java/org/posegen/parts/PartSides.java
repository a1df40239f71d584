package org.posegen.parts;

import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;

/**
 * Whether a part map keeps left and right apart: a part of a side (its first bone named
 * {@code ..._l} or {@code ..._r}, with a bone of the other side's name) belongs where its pixels'
 * centre lies nearer its own bones than its twin's. The automatic map always does (issue "Body
 * parts" asserts it on every figure); a map edited by hand or by another program may have the sides
 * swapped, and posed, the left sleeve then follows the right arm. Picture pixels; stateless.
 */
public final class PartSides {
    private PartSides() {
    }

    /** The parts of a side and their twins' parts, as pairs {part, twin part}, for {@code groups}' rig. */
    public static List<int[]> sided(PartGroups groups) {
        SkeletonData rig = groups.rig();
        List<int[]> r = new ArrayList<>();
        for (int p = 1; p < groups.partCount(); p++) {
            String name = rig.bone(groups.firstBone(p)).name();
            if (!name.endsWith("_l") && !name.endsWith("_r")) {
                continue;
            }
            int twin = rig.indexOf(name.substring(0, name.length() - 1) + (name.endsWith("_l") ? "r" : "l"));
            if (twin >= 0 && groups.partOf(twin) != p) {
                r.add(new int[]{p, groups.partOf(twin)});
            }
        }
        return r;
    }

    /**
     * The names of the parts of a side whose pixels' centre lies nearer their twin's bones than their
     * own (labels row by row, -1 for none); empty when the sides are kept apart.
     */
    public static List<String> swapped(short[] labels, int width, PartGroups groups) {
        int n = groups.partCount();
        double[] sx = new double[n], sy = new double[n];
        long[] count = new long[n];
        for (int i = 0; i < labels.length; i++) {
            int l = labels[i];
            if (l >= 0 && l < n) {
                sx[l] += i % width + 0.5;
                sy[l] += i / width + 0.5;
                count[l]++;
            }
        }
        List<String> r = new ArrayList<>();
        for (int[] pair : sided(groups)) {
            int p = pair[0];
            if (count[p] == 0) {
                continue;
            }
            double cx = sx[p] / count[p], cy = sy[p] / count[p];
            if (distance(groups, p, cx, cy) >= distance(groups, pair[1], cx, cy)) {
                r.add(groups.name(p));
            }
        }
        return r;
    }

    /** The distance from (x, y) to the nearest bone of part p. */
    public static double distance(PartGroups groups, int p, double x, double y) {
        double best = Double.MAX_VALUE;
        for (int b : groups.bones(p)) {
            BoneData d = groups.rig().bone(b);
            double vx = d.endX() - d.startX(), vy = d.endY() - d.startY(), len2 = vx * vx + vy * vy;
            double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((x - d.startX()) * vx + (y - d.startY()) * vy) / len2));
            best = Math.min(best, Math.hypot(x - d.startX() - t * vx, y - d.startY() - t * vy));
        }
        return best;
    }
}
