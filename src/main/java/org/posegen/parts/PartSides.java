package org.posegen.parts;

import java.util.ArrayList;
import java.util.List;

import org.posegen.math.Geometry;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Mirror;

/**
 * Whether a part map keeps left and right apart: a part of a side (its first bone named
 * {@code ..._l} or {@code ..._r}, or {@code _L}/{@code _R}, with a bone of the other side's name) belongs where its pixels'
 * centre lies nearer its own bones than its twin's. The automatic map always does (issue "Body
 * parts" asserts it on every figure); a map edited by hand or by another program may have the sides
 * swapped, and posed, the left sleeve then follows the right arm. Picture pixels; stateless.
 */
public final class PartSides {
    private PartSides() {
    }

    /**
     * The parts of a side and their twins' parts, as pairs {part, twin part}, for {@code groups}' rig:
     * the sides as mirroring a pose pairs them ({@link Mirror#counterparts}).
     */
    public static List<int[]> sided(PartGroups groups) {
        int[] twin = Mirror.counterparts(groups.rig());
        List<int[]> r = new ArrayList<>();
        for (int p = 1; p < groups.partCount(); p++) {
            int first = groups.firstBone(p), other = groups.partOf(twin[first]);
            if (twin[first] != first && other != p) {
                r.add(new int[]{p, other});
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
            best = Math.min(best, Geometry.pointSegmentDistance(x, y, d.startX(), d.startY(), d.endX(), d.endY()));
        }
        return best;
    }
}
