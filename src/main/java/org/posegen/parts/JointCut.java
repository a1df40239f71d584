package org.posegen.parts;

import org.posegen.math.Geometry;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;

/**
 * Moves the boundary between each limb drawn in front of the body part (an arm: a part hanging off
 * the body with parts hanging off it in turn, drawn above the body) and the body to the cheapest cut
 * between them near their joint ({@link GridMinCut}). Only cells of the two parts within the blend
 * band plus {@link #REACH} of the limb's half widths from the joint may change. The cut separates the
 * limb's seeds (the cells within half its half width of its bones past the blend band, the cells next
 * to the parts hanging off it, its cells on the rim of that disk) from the body's (its core, see
 * {@link TorsoCore}, its cells on the rim, and its cells next to another part, such as the head,
 * behind the line through the joint across the limb's first bone). The last keep the cut from
 * ending on the neck: behind its joint a limb never borders another part, the body lies between,
 * and a cut that reached the head's boundary there would run for free along it and hand the limb
 * the chest between the collar and the sleeve (a fitted rig's shoulders, flat and low with the
 * spine ending at them, leave the core far below the collar). A step between two cells costs its
 * length (the 8-neighbour weights that make a cut's cost its length in any direction) divided by
 * {@code 1 + LINE_DISCOUNT * colour step}: the cut follows a drawn line or a change of colour where
 * there is one, and where there is none (a sleeve of the shirt's colour, no seam) it is the shortest
 * way across, straight over the arm at the armpit. Within the blend band the core seeds nothing, so
 * the cut may cross it: the band's shared weights keep the joint closed. A limb drawn behind the body
 * (a leg) meets it under the body's own outline, which the grown map already follows, and the head
 * (no part hangs off it) keeps its neck. A seamless limb ({@link LimbReach#seamless}: no line along
 * its body side, so no line for the cut to follow and a disk that reaches far over the chest) has
 * its bones seeded from the joint on, not only past the band, and every cell it may not reach is a
 * body seed: the cut runs across the arm at the joint and down the arm's side as wide as the
 * silhouette shows it, not to the neck's base. Lengths in picture pixels; works on the calling thread.
 */
final class JointCut {
    /** The cut stays within this many of the part's half widths (plus the band) from its joint. */
    static final double REACH = 3;
    /** How much cheaper a cut is along a full colour step than across one colour. */
    static final float LINE_DISCOUNT = 48;
    private static final float AXIS = (float) (Math.PI / 8), DIAGONAL = (float) (Math.PI / (8 * Math.sqrt(2)));

    private JointCut() {
    }

    /**
     * Re-cuts every part hanging off the body part in {@code label} (per padded cell of {@code g}, a
     * part or {@link PartMap#NONE}); {@code bodySeed}: the cells the body part was seeded on.
     */
    static void apply(PartGrid g, short[] label, PartGroups groups, double[] band, LimbReach reach, boolean[] bodySeed) {
        for (int p = 1; p < groups.partCount(); p++) {
            if (groups.parentPart(p) == 0 && groups.hasChildPart(p) && groups.drawRank(p) > groups.drawRank(0)) {
                cut(g, label, groups, p, band[p], reach, bodySeed);
            }
        }
    }

    private static void cut(PartGrid g, short[] label, PartGroups groups, int p, double band, LimbReach reach, boolean[] bodySeed) {
        int f = g.factor;
        double[] j = groups.joint(p);
        double half = Math.max(f, Math.min(reach.halfWidth(p), 2 * reach.narrowHalfWidth(p)));
        double radius = band + REACH * half;
        int x0 = Math.max(0, (int) Math.floor((j[0] - radius) / f)), y0 = Math.max(0, (int) Math.floor((j[1] - radius) / f));
        int x1 = Math.min(g.width - 1, (int) Math.floor((j[0] + radius) / f)), y1 = Math.min(g.height - 1, (int) Math.floor((j[1] + radius) / f));
        if (x1 < x0 || y1 < y0) {
            return;
        }
        int lw = x1 - x0 + 1, lh = y1 - y0 + 1;
        GridMinCut cut = new GridMinCut(lw, lh);
        boolean[] inside = new boolean[lw * lh];
        int members = 0;
        for (int y = 0; y < lh; y++) {
            for (int x = 0; x < lw; x++) {
                int c = g.index(x0 + x, y0 + y);
                if (g.opaque[c] && (label[c] == 0 || label[c] == p) && distance(g, x0 + x, y0 + y, j) <= radius) {
                    cut.include(x, y);
                    inside[y * lw + x] = true;
                    members++;
                }
            }
        }
        if (members == 0) {
            return;
        }
        int s = g.stride;
        int[] step = new int[8];
        for (int k = 0; k < 8; k++) {
            step[k] = GridMinCut.DY[k] * s + GridMinCut.DX[k];
        }
        boolean sourceSeen = false, sinkSeen = false;
        for (int y = 0; y < lh; y++) {
            for (int x = 0; x < lw; x++) {
                if (!inside[y * lw + x]) {
                    continue;
                }
                int c = g.index(x0 + x, y0 + y);
                boolean inBand = distance(g, x0 + x, y0 + y, j) <= band;
                for (int k = 0; k < 8; k += 2) {
                    if (cut.included(x + GridMinCut.DX[k], y + GridMinCut.DY[k])) {
                        int d = g.index(x0 + x + GridMinCut.DX[k], y0 + y + GridMinCut.DY[k]);
                        cut.capacity(x, y, k, cost(g, c, d, step[k], k));
                    }
                }
                int seed = 0; // 1 source, -1 sink
                for (int k = 0; k < 8 && seed == 0; k++) {
                    int d = c + step[k];
                    int l = label[d];
                    boolean member = x + GridMinCut.DX[k] >= 0 && y + GridMinCut.DY[k] >= 0 && x + GridMinCut.DX[k] < lw
                            && y + GridMinCut.DY[k] < lh && inside[(y + GridMinCut.DY[k]) * lw + x + GridMinCut.DX[k]];
                    if (l > 0 && l != p && hangsOff(groups, l, p)) {
                        seed = 1; // next to a part hanging off this one: stays joined to it
                    } else if (l > 0 && l != p && behind(g, x0 + x, y0 + y, j, groups, p)) {
                        seed = -1; // next to another part on the body's side of the joint: the body lies between
                    } else if (!member && g.opaque[d] && (l == 0 || l == p)) {
                        seed = label[c] == p ? 1 : -1; // on the rim: keeps its part
                    }
                }
                if ((bodySeed[c] && !inBand) || (reach.seamless(p) && !reach.allows(p, c))) {
                    seed = -1;
                }
                if (seed != 0) {
                    cut.fix(x, y, seed > 0);
                    sourceSeen |= seed > 0;
                    sinkSeen |= seed < 0;
                }
            }
        }
        sourceSeen |= seedBones(g, cut, groups, p, x0, y0, lw, lh, inside, j, reach.seamless(p) ? 0 : band, half, reach, bodySeed);
        if (!sourceSeen || !sinkSeen) {
            return;
        }
        cut.solve();
        for (int y = 0; y < lh; y++) {
            for (int x = 0; x < lw; x++) {
                if (inside[y * lw + x]) {
                    label[g.index(x0 + x, y0 + y)] = (short) (cut.sourceSide(x, y) ? p : 0);
                }
            }
        }
        outlinesToTheirInside(g, label, p, x0, y0, lw, lh, inside);
    }

    /**
     * Fixes to the source the member cells within half of part p's half width of its bones, farther
     * than {@code from} from the joint: a blob, not a line, so the cut cannot wrap the bone in a thin
     * tube; true if any.
     */
    private static boolean seedBones(PartGrid g, GridMinCut cut, PartGroups groups, int p, int x0, int y0, int lw, int lh,
                                     boolean[] inside, double[] j, double from, double half, LimbReach reach, boolean[] bodySeed) {
        SkeletonData rig = groups.rig();
        int f = g.factor;
        double near = Math.max(f, 0.5 * half);
        boolean any = false;
        for (int y = 0; y < lh; y++) {
            for (int x = 0; x < lw; x++) {
                int c = g.index(x0 + x, y0 + y);
                if (!inside[y * lw + x] || distance(g, x0 + x, y0 + y, j) <= from || !reach.allows(p, c) || bodySeed[c]) {
                    continue;
                }
                double px = (x0 + x + 0.5) * f, py = (y0 + y + 0.5) * f;
                for (int b : groups.bones(p)) {
                    BoneData d = rig.bone(b);
                    if (Geometry.pointSegmentDistanceSq(px, py, d.startX(), d.startY(), d.endX(), d.endY()) <= near * near) {
                        cut.fix(x, y, true);
                        any = true;
                        break;
                    }
                }
            }
        }
        return any;
    }

    /** True when grid cell (cx, cy) lies behind the line through joint j across part p's first bone. */
    private static boolean behind(PartGrid g, int cx, int cy, double[] j, PartGroups groups, int p) {
        BoneData d = groups.rig().bone(groups.firstBone(p));
        return ((cx + 0.5) * g.factor - j[0]) * (d.endX() - d.startX()) + ((cy + 0.5) * g.factor - j[1]) * (d.endY() - d.startY()) < 0;
    }

    /** True when part l hangs off part p (p is among its ancestors). */
    private static boolean hangsOff(PartGroups groups, int l, int p) {
        for (int q = groups.parentPart(l); q >= 0; q = q == 0 ? -1 : groups.parentPart(q)) {
            if (q == p) {
                return true;
            }
        }
        return false;
    }

    /** The capacity of the step from padded cell c to its neighbour d = c + off (step k). */
    private static float cost(PartGrid g, int c, int d, int off, int k) {
        float colour = PartMapper.colourStep(g.colour[c], g.colour[d]);
        int before = c - off, after = d + off;
        if (g.opaque[before] && g.opaque[after]) {
            colour = Math.max(colour, PartMapper.colourStep(g.colour[before], g.colour[after]));
        }
        return (k < 4 ? AXIS : DIAGONAL) * g.factor / (1 + LINE_DISCOUNT * colour);
    }

    /** Pixels from the silhouette within which a cell counts as on a part's own outline. */
    static final int OUTLINE = 5;

    /**
     * A cut may run along the inner edge of an outline on the silhouette for next to nothing, and
     * leave one of the two parts a strip of the other's outline: a cell of either part near the
     * silhouette (within {@link #OUTLINE} pixels), next to the other part and with no cell of its own
     * part's inside (not near the silhouette) as near, passes to the other part, repeatedly, within
     * the region.
     */
    private static void outlinesToTheirInside(PartGrid g, short[] label, int p, int x0, int y0, int lw, int lh, boolean[] inside) {
        int r = Math.max(1, Math.round((float) OUTLINE / g.factor));
        int ew = lw + 2 * r, eh = lh + 2 * r;
        boolean[] near = silhouetteBand(g, x0 - r, y0 - r, ew, eh, r);
        int s = g.stride;
        int[] four = {1, -1, s, -s};
        int[] candidates = new int[lw * lh];
        int n = 0;
        for (int y = 0; y < lh; y++) {
            for (int x = 0; x < lw; x++) {
                if (inside[y * lw + x] && near[(y + r) * ew + x + r]) {
                    candidates[n++] = y * lw + x;
                }
            }
        }
        // a cell moves at most once: where neither part's inside is near (an arm thinner than the
        // outline band), cells would otherwise pass from one side to the other for ever
        boolean[] moved = new boolean[n];
        for (boolean changed = true; changed; ) {
            changed = false;
            for (int k = 0; k < n; k++) {
                if (moved[k]) {
                    continue;
                }
                int x = candidates[k] % lw, y = candidates[k] / lw, c = g.index(x0 + x, y0 + y);
                short own = label[c], other = (short) (own == 0 ? p : 0);
                boolean next = false;
                for (int d : four) {
                    next |= label[c + d] == other;
                }
                if (next && !nearInside(g, label, near, ew, eh, x0 - r, y0 - r, x + r, y + r, r, own)) {
                    label[c] = other;
                    moved[k] = true;
                    changed = true;
                }
            }
        }
    }

    /** True when a cell of part l's inside (opaque, not near the silhouette) lies within r cells of box cell (ex, ey). */
    private static boolean nearInside(PartGrid g, short[] label, boolean[] near, int ew, int eh, int bx, int by, int ex, int ey,
                                      int r, int l) {
        for (int y = Math.max(0, ey - r); y <= Math.min(eh - 1, ey + r); y++) {
            for (int x = Math.max(0, ex - r); x <= Math.min(ew - 1, ex + r); x++) {
                int gx = bx + x, gy = by + y;
                if (gx < 0 || gy < 0 || gx >= g.width || gy >= g.height || near[y * ew + x]) {
                    continue;
                }
                int i = g.index(gx, gy);
                if (g.opaque[i] && label[i] == l) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Per cell of the ew x eh box at grid cell (bx, by): true when a transparent cell (or the
     * picture's outside) lies within r cells (a square window), from a summed-area table.
     */
    private static boolean[] silhouetteBand(PartGrid g, int bx, int by, int ew, int eh, int r) {
        int tw = ew + 2 * r + 1, th = eh + 2 * r + 1;
        int[] sum = new int[tw * th]; // sum[(y + 1) * tw + x + 1]: clear cells in [0, x] x [0, y] of the box grown by r
        for (int y = 0; y < th - 1; y++) {
            for (int x = 0; x < tw - 1; x++) {
                int gx = bx - r + x, gy = by - r + y;
                boolean clear = gx < 0 || gy < 0 || gx >= g.width || gy >= g.height || !g.opaque[g.index(gx, gy)];
                sum[(y + 1) * tw + x + 1] = (clear ? 1 : 0) + sum[y * tw + x + 1] + sum[(y + 1) * tw + x] - sum[y * tw + x];
            }
        }
        boolean[] near = new boolean[ew * eh];
        int d = 2 * r + 1;
        for (int y = 0; y < eh; y++) {
            for (int x = 0; x < ew; x++) {
                near[y * ew + x] = sum[(y + d) * tw + x + d] - sum[y * tw + x + d] - sum[(y + d) * tw + x] + sum[y * tw + x] > 0;
            }
        }
        return near;
    }

    private static double distance(PartGrid g, int cx, int cy, double[] j) {
        return Math.hypot((cx + 0.5) * g.factor - j[0], (cy + 0.5) * g.factor - j[1]);
    }
}
