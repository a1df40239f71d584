package org.posegen.parts;

import java.util.ArrayDeque;

import org.posegen.skeleton.SkeletonData;

/**
 * Where the end bone of a limb (a hand, a foot) stops in the drawing. A rig's end bone often runs
 * a little past the hand it stands for: a fitted hand laid on the hip ends on the trousers, and
 * seeded along its whole length the hand's part would carry a piece of them away. Walking from the
 * bone's tip back towards its start, each cell is tested for the flat region it lies in (the cells
 * reached from it without crossing a drawn line ({@link LimbReach#onLine}) or a colour step of
 * {@link PartMapper#INK_EDGE}): a region that reaches beyond the part's own reach ({@link LimbReach})
 * belongs to something larger than the hand (the trousers, the coat), so the bone stops before it (the reach of the
 * parts the limb hangs from counts too: a bare forearm's skin runs on to the hand);
 * the walk ends at the first cell whose region the hand's reach holds (the hand itself), and never
 * takes more than {@link #MAX_TRIM} of the bone. Only the last bone of a part that hangs off another
 * limb and carries no part itself is trimmed (on a biped the hands and the feet). Lengths in picture
 * pixels; computed on the calling thread, allocates per call.
 */
final class LimbTips {
    /** At most this fraction of an end bone is trimmed (a bone lying wholly on the body is left as placed). */
    static final double MAX_TRIM = 0.75;

    private LimbTips() {
    }

    /**
     * The rest segments of the rig ({x0, y0, x1, y1} per bone, as {@link SkeletonData#restSegments}),
     * each trimmed end bone's end moved back along it to where the drawn hand or foot ends.
     */
    static double[] trimmed(PartGrid g, PartGroups groups, LimbReach reach) {
        SkeletonData rig = groups.rig();
        double[] seg = rig.restSegments(new double[4 * rig.boneCount()]);
        int[] region = new int[g.opaque.length]; // per cell the flat region found (0: none yet)
        java.util.List<Boolean> escaping = new java.util.ArrayList<>(java.util.List.of(false));
        for (int b = 0; b < rig.boneCount(); b++) {
            int p = groups.partOf(b);
            if (p == 0 || groups.parentPart(p) <= 0 || groups.hasChildPart(p) || hasChildIn(rig, groups, b, p)) {
                continue;
            }
            double ax = seg[4 * b], ay = seg[4 * b + 1], bx = seg[4 * b + 2], by = seg[4 * b + 3];
            double length = Math.hypot(bx - ax, by - ay), step = 0.5 * g.factor, kept = length;
            for (double s = 0; s <= MAX_TRIM * length; s += step) {
                double t = 1 - s / length;
                int cx = (int) Math.floor((ax + t * (bx - ax)) / g.factor), cy = (int) Math.floor((ay + t * (by - ay)) / g.factor);
                if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height) {
                    continue;
                }
                int i = g.index(cx, cy);
                if (!g.opaque[i] || LimbReach.onLine(g, i)) {
                    continue; // past the silhouette or on a line: the regions on either side decide
                }
                if (region[i] == 0) {
                    escaping.add(escapes(g, reach, groups, p, i, region, escaping));
                }
                if (!escaping.get(region[i])) {
                    break; // the hand itself
                }
                kept = Math.max(0, length - s - step);
            }
            if (kept < length) {
                double t = kept / length;
                seg[4 * b + 2] = ax + t * (bx - ax);
                seg[4 * b + 3] = ay + t * (by - ay);
            }
        }
        return seg;
    }

    /**
     * Flood-fills the flat region of cell {@code start}, marking its cells {@code id} in {@code region},
     * and tells whether it reaches a cell part {@code p} may not take or a region found escaping
     * before (the fill stops there, so a region may be marked in pieces under several ids).
     */
    private static boolean escapes(PartGrid g, LimbReach reach, PartGroups groups, int p, int start, int[] region, java.util.List<Boolean> escaping) {
        int id = escaping.size();
        int colour = g.colour[start], s = g.stride;
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        queue.add(start);
        region[start] = id;
        while (!queue.isEmpty()) {
            int u = queue.poll();
            if (!heldByLimb(reach, groups, p, u)) {
                return true;
            }
            for (int v : new int[]{u + 1, u - 1, u + s, u - s}) {
                if (!g.opaque[v] || region[v] == id || LimbReach.onLine(g, v)
                        || PartMapper.colourStep(colour, g.colour[v]) >= PartMapper.INK_EDGE) {
                    continue;
                }
                if (region[v] != 0) {
                    if (escaping.get(region[v])) {
                        return true; // met a region found escaping before (its fill stopped early)
                    }
                    continue;
                }
                region[v] = id;
                queue.add(v);
            }
        }
        return false;
    }

    /** True when part {@code p} or a part of the limb it hangs from (up to the body part, not included) may take the cell. */
    private static boolean heldByLimb(LimbReach reach, PartGroups groups, int p, int cell) {
        for (int q = p; q > 0; q = groups.parentPart(q)) {
            if (reach.allows(q, cell)) {
                return true;
            }
        }
        return false;
    }

    private static boolean hasChildIn(SkeletonData rig, PartGroups groups, int bone, int p) {
        for (int b = 0; b < rig.boneCount(); b++) {
            if (rig.bone(b).parent() == bone && groups.partOf(b) == p) {
                return true;
            }
        }
        return false;
    }
}
