package org.posegen.parts;

import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;

/**
 * Two legs drawn as one piece from the hips down to where they are drawn apart: a skirt, a coat's or
 * a dress's lower part, trousers whose legs touch with no line between them. The legs are the two
 * sibling parts {@link Crotch#siblings} pairs (the thighs). They are drawn apart from the top of the
 * background between them (the gap: a skirt's hem, the crotch of trousers drawn as one shape), or
 * from the top of a dark line drawn between them that runs up from the gap ({@link DarkLines}: two
 * trouser legs drawn side by side, each in its outline, dark on dark cloth too), whichever is higher.
 * The line may begin up to {@link #MAX_FOOT} of a thigh above the gap, or above the legs' end when no
 * background shows between them: shoes drawn touching, filled dark, lie between. That depth, along
 * the legs' mean direction, is the crotch line.
 *
 * <p>Above the crotch line the garment is weighted as a rigger weights a skirt mesh, smoothly by
 * position alone: the hips at its top giving way to the thighs over half its depth (or half a
 * thigh), across it from the one leg's side to the other's by a smoothstep between the two thigh
 * bones' lines, and down each leg from bone to bone by depth. Every part of the two legs and the
 * part they hang off takes these weights there ({@link #blend}), so the garment's pieces, cut apart
 * by the part map, move as one: it bends between the legs and never opens. The weights come in over
 * a blend radius above the hip joints and go out over a quarter of one below the crotch line, where
 * the legs are apart; a crotch line less than a blend radius below the joints (legs drawn apart
 * from the hips) weighs in only in part. Two siblings that touch only above their joints (arms
 * whose parts meet at the neck) are not joined. Below the crotch line the legs move as legs: neither continues under the
 * other ({@link #apart}), so no tongue of one leg hangs between them once they part.
 *
 * <p>Picture pixels, y down; immutable.
 */
final class JoinedLegs {
    /** Radius of the grey-level closing that tells a drawn line between the legs, in pixels (a line up to 8 px wide). */
    static final int LINE_RADIUS = 4;
    /**
     * How much darker than the cloth beside it a line between the legs is, in grey levels of 255 (less
     * than {@link DarkLines#DEPTH}: a dark outline on dark trousers still tells two legs).
     */
    static final int LINE_DEPTH = 20;
    /** Shortest seam along which two legs touch below their joints, as a share of the thigh (shorter: arms whose parts meet at the neck). */
    static final double MIN_SEAM = 0.2;
    /**
     * Depth below the crotch line over which the garment's weights go out, as a share of the blend
     * radius: short, as the legs there are apart and a longer blend smears their tops sideways.
     */
    static final double OUT_RAMP = 0.25;
    /** Rows in a row without the line that still continue it (anti-aliasing, a crossing seam). */
    static final int LINE_MISSES = 3;
    /** Shortest line between the legs, as a share of the thigh (shorter: the outlines meeting above the gap). */
    static final double MIN_LINE = 0.1;
    /**
     * Farthest above the gap (or the legs' end) the line between the legs may begin, as a share of the
     * thigh: shoes or feet drawn touching lie between them.
     */
    static final double MAX_FOOT = 0.3;

    /** Two legs hanging side by side off one part, and where they are one piece. */
    static final class Pair {
        final int a, b;            // the legs' first parts
        final int hipPart;         // the part they hang off
        final double mx, my, ux, uy; // depth axis: from the joints' middle along the legs' mean direction
        final double[] lineA, lineB; // per leg {depth0, lateral0, depth1, lateral1} of its first bone
        final double joints;       // depth of the deeper joint
        final boolean joined;      // whether the two touch between their bones below the joints (legs, not arms meeting at the neck)
        final double crotch;       // depth of the crotch line
        final double radius;       // blend radius: the larger of the two legs' joint bands
        final double hipDepth;     // depth below the joints over which the hips give way to the thighs
        final int hipA, hipB;      // bones the legs' first bones hang off
        final int[] chainA, chainB; // each leg's bones (its parts and theirs below), by start depth
        final double[] startA, startB, bandA, bandB;

        private Pair(PartMap map, int[] argb, int[][] box, int a, int b) {
            PartGroups g = map.groups();
            SkeletonData rig = g.rig();
            this.a = a;
            this.b = b;
            hipPart = g.parentPart(a);
            BoneData ba = rig.bone(g.firstBone(a)), bb = rig.bone(g.firstBone(b));
            double ax = ba.endX() - ba.startX(), ay = ba.endY() - ba.startY(), bx = bb.endX() - bb.startX(), by = bb.endY() - bb.startY();
            double la = Math.hypot(ax, ay), lb = Math.hypot(bx, by);
            double vx = ax / la + bx / lb, vy = ay / la + by / lb, vl = Math.hypot(vx, vy);
            ux = vx / vl;
            uy = vy / vl;
            mx = (ba.startX() + bb.startX()) / 2;
            my = (ba.startY() + bb.startY()) / 2;
            lineA = new double[]{depth(ba.startX(), ba.startY()), lateral(ba.startX(), ba.startY()), depth(ba.endX(), ba.endY()), lateral(ba.endX(), ba.endY())};
            lineB = new double[]{depth(bb.startX(), bb.startY()), lateral(bb.startX(), bb.startY()), depth(bb.endX(), bb.endY()), lateral(bb.endX(), bb.endY())};
            joints = Math.max(lineA[0], lineB[0]);
            radius = Math.max(1, Math.max(map.bandRadius(a), map.bandRadius(b)));
            hipA = ba.parent();
            hipB = bb.parent();
            chainA = byDepth(rig, chain(g, a));
            chainB = byDepth(rig, chain(g, b));
            startA = starts(rig, chainA);
            startB = starts(rig, chainB);
            bandA = bands(map, chainA);
            bandB = bands(map, chainB);
            joined = seam(map, box[a]) >= Math.max(Crotch.MIN_CONTACT, MIN_SEAM * (la + lb) / 2);
            crotch = joined ? crotchLine(map, argb, (la + lb) / 2)
                    : Math.min(Math.min(lineA[2], lineB[2]), gapTop(map)); // limbs meeting elsewhere: the cloth down to the first gap
            hipDepth = Math.max(radius, Math.min(crotch - joints, (la + lb) / 2) / 2);
        }

        /** The bones sorted by their start's depth. */
        private int[] byDepth(SkeletonData rig, int[] bones) {
            return java.util.Arrays.stream(bones).boxed()
                    .sorted(java.util.Comparator.comparingDouble(b -> depth(rig.bone(b).startX(), rig.bone(b).startY())))
                    .mapToInt(Integer::intValue).toArray();
        }

        private double[] starts(SkeletonData rig, int[] bones) {
            double[] out = new double[bones.length];
            for (int k = 0; k < bones.length; k++) {
                out[k] = depth(rig.bone(bones[k]).startX(), rig.bone(bones[k]).startY());
            }
            return out;
        }

        /** Per bone the blend radius of the joint at its start: its part's band, or the pair's radius inside a part. */
        private double[] bands(PartMap map, int[] bones) {
            double[] out = new double[bones.length];
            for (int k = 0; k < bones.length; k++) {
                int part = map.groups().partOf(bones[k]);
                double r = map.groups().firstBone(part) == bones[k] ? map.bandRadius(part) : radius;
                out[k] = r > 0 ? r : radius;
            }
            return out;
        }

        double depth(double x, double y) {
            return (x - mx) * ux + (y - my) * uy;
        }

        double lateral(double x, double y) {
            return -(x - mx) * uy + (y - my) * ux;
        }

        /** Lateral place of a leg's first bone's line (extended) at depth d. */
        private static double along(double[] line, double d) {
            double span = line[2] - line[0];
            return Math.abs(span) < 1e-9 ? line[1] : line[1] + (line[3] - line[1]) * (d - line[0]) / span;
        }

        /** Picture pixel at (depth, lateral), -1 outside the picture. */
        private int pixel(PartMap map, double d, double s) {
            double x = mx + d * ux - s * uy, y = my + d * uy + s * ux;
            int px = (int) Math.floor(x), py = (int) Math.floor(y);
            return px < 0 || py < 0 || px >= map.width() || py >= map.height() ? -1 : py * map.width() + px;
        }

        /**
         * The crotch line's depth: the first row across the middle of the strip between the legs'
         * first bones (a tenth in from each) holding background, or the legs' end; then higher, to
         * the top of a dark line that runs up from there between them, when it runs at least
         * {@link #MIN_LINE} of a thigh.
         */
        private double crotchLine(PartMap map, int[] argb, double thigh) {
            return lineTop(map, argb, (int) Math.ceil(joints), gapTop(map), thigh);
        }

        /** The deepest end of the legs' bones. */
        private double end(SkeletonData rig) {
            double end = joints;
            for (int[] chain : new int[][]{chainA, chainB}) {
                for (int bone : chain) {
                    BoneData d = rig.bone(bone);
                    end = Math.max(end, depth(d.endX(), d.endY()));
                }
            }
            return end;
        }

        /** The first row (a depth) across the middle of the strip between the legs' first bones (a tenth in from each) holding background, or the legs' end. */
        private int gapTop(PartMap map) {
            short[] label = map.labels();
            double end = end(map.groups().rig());
            for (int d = (int) Math.ceil(joints); d < end; d++) {
                double sa = along(lineA, d), sb = along(lineB, d), lo = Math.min(sa, sb), span = Math.abs(sb - sa);
                for (double f = 0.1; f <= 0.9 + 1e-9; f += span > 10 ? 1 / span : 0.1) {
                    int i = pixel(map, d + 0.5, lo + f * span);
                    if (i < 0 || label[i] < 0) {
                        return d;
                    }
                }
            }
            return (int) Math.floor(end);
        }

        /**
         * Pixel pairs along which the two legs touch below the joints (by more than half a blend
         * radius) and between their bones: legs drawn side by side, not two arms whose parts meet at the neck.
         */
        private int seam(PartMap map, int[] boxA) {
            short[] label = map.labels();
            int w = map.width(), h = map.height(), n = 0;
            for (int y = Math.max(0, boxA[1] - 1); y <= boxA[3]; y++) { // every pair starts within a pixel of a's box
                for (int x = Math.max(0, boxA[0] - 1); x <= boxA[2] && x + 1 < w; x++) {
                    int l = label[y * w + x];
                    if (l != a && l != b) {
                        continue;
                    }
                    int o = l == a ? b : a;
                    for (int k = 0; k < 2; k++) {
                        int xx = x + 1 - k, yy = y + k;
                        if (yy < h && label[yy * w + xx] == o) {
                            double cx = (x + xx) / 2.0 + 0.5, cy = (y + yy) / 2.0 + 0.5, d = depth(cx, cy), s = lateral(cx, cy);
                            double sa = along(lineA, d), sb = along(lineB, d);
                            n += d > joints + radius / 2 && s > Math.min(sa, sb) && s < Math.max(sa, sb) ? 1 : 0;
                        }
                    }
                }
            }
            return n;
        }

        /** Depth of the top of a dark line running up between the legs from depth {@code gap}, or gap when there is none. */
        private double lineTop(PartMap map, int[] argb, int d0, int gap, double thigh) {
            if (gap <= d0) {
                return gap;
            }
            int w = map.width();
            float[] corners = new float[8];
            int k = 0;
            for (int d : new int[]{d0, gap}) {
                for (double[] line : new double[][]{lineA, lineB}) {
                    double s = along(line, d);
                    corners[k++] = (float) (mx + d * ux - s * uy);
                    corners[k++] = (float) (my + d * uy + s * ux);
                }
            }
            double[] r = org.posegen.math.Bounds.of(corners);
            int x0 = Math.max(0, (int) Math.floor(r[0]) - 1), y0 = Math.max(0, (int) Math.floor(r[1]) - 1);
            int x1 = Math.min(w - 1, (int) Math.ceil(r[2]) + 1), y1 = Math.min(map.height() - 1, (int) Math.ceil(r[3]) + 1);
            if (x1 < x0 || y1 < y0) {
                return gap;
            }
            int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
            int[] rgb = new int[bw * bh];
            boolean[] seen = new boolean[bw * bh];
            for (int y = y0; y <= y1; y++) {
                for (int x = x0; x <= x1; x++) {
                    int i = y * w + x, j = (y - y0) * bw + x - x0;
                    seen[j] = map.labels()[i] >= 0;
                    rgb[j] = argb[i];
                }
            }
            boolean[] line = DarkLines.of(rgb, seen, bw, bh, LINE_RADIUS, LINE_DEPTH);
            double shortest = MIN_LINE * thigh, foot = MAX_FOOT * thigh;
            int top = gap, bottom = -1, misses = 0;
            for (int d = gap - 1; d >= d0; d--) {
                if (lineRow(map, line, x0, y0, bw, bh, d)) {
                    bottom = bottom < 0 ? d : bottom;
                    top = d;
                    misses = 0;
                } else if (bottom >= 0 && ++misses > LINE_MISSES) {
                    if (bottom - top + 1 >= shortest) {
                        return top;
                    }
                    bottom = -1; // a short piece (a shoe's or a hem's edge): look on above it
                    misses = 0;
                }
                if (bottom < 0 && gap - d > foot) {
                    break;
                }
            }
            return bottom >= 0 && bottom - top + 1 >= shortest ? top : gap;
        }

        /**
         * Whether the line crosses the strip between the legs at depth d: in a few of its samples
         * (a line along the legs), not in most (a hem, a belt, shoes drawn dark).
         */
        private boolean lineRow(PartMap map, boolean[] line, int x0, int y0, int bw, int bh, int d) {
            int w = map.width();
            double sa = along(lineA, d), sb = along(lineB, d), lo = Math.min(sa, sb), span = Math.abs(sb - sa);
            int n = 0, on = 0;
            for (double f = 0.2; f <= 0.8 + 1e-9; f += span > 10 ? 1 / span : 0.1) {
                int i = pixel(map, d + 0.5, lo + f * span);
                if (i < 0) {
                    continue;
                }
                int x = i % w - x0, y = i / w - y0;
                n++;
                on += x >= 0 && y >= 0 && x < bw && y < bh && line[y * bw + x] ? 1 : 0;
            }
            return on > 0 && 2 * on <= n;
        }

        /** Which leg part q is on: 0 for a's, 1 for b's, 2 for the part they hang off, -1 for none. */
        int side(PartGroups g, int q) {
            if (q == hipPart) {
                return 2;
            }
            for (int r = q; r >= 0; r = g.parentPart(r)) {
                if (r == a || r == b) {
                    return r == a ? 0 : 1;
                }
            }
            return -1;
        }

        /** How much the garment's weights apply at depth d, 0..1. */
        double zone(double d) {
            if (!joined) {
                return 0;
            }
            double strength = smooth((crotch - joints) / radius);
            return strength * smooth((d - joints) / radius + 1) * (1 - smooth((d - crotch) / (OUT_RAMP * radius)));
        }

        /** The garment's weights at (x, y), added into {@code row} (by bone) times {@code f}. */
        void weights(double x, double y, double f, double[] row) {
            double d = depth(x, y), s = lateral(x, y);
            double sa = along(lineA, d), sb = along(lineB, d);
            double t = Math.abs(sb - sa) < 1e-9 ? 0.5 : smooth((s - sa) / (sb - sa)); // b's side
            double hip = 1 - smooth((d - joints) / hipDepth);
            row[hipA] += f * hip * (1 - t);
            row[hipB] += f * hip * t;
            down(chainA, startA, bandA, d, f * (1 - hip) * (1 - t), row);
            down(chainB, startB, bandB, d, f * (1 - hip) * t, row);
        }

        /** Shares {@code f} among a leg's bones by depth: each from its start on, blended over its joint's band. */
        private static void down(int[] chain, double[] start, double[] band, double d, double f, double[] row) {
            if (f <= 0) {
                return;
            }
            double above = 1, sum = 0;
            double[] share = new double[chain.length];
            for (int k = 0; k < chain.length; k++) {
                double below = k + 1 < chain.length ? smooth((d - start[k + 1]) / (2 * band[k + 1]) + 0.5) : 0;
                share[k] = Math.max(0, above - below);
                sum += share[k];
                above = Math.min(above, below);
            }
            for (int k = 0; k < chain.length; k++) {
                row[chain[k]] += sum > 0 ? f * share[k] / sum : (k == 0 ? f : 0);
            }
        }
    }

    private final Pair[] pairs;
    private final int[] pairOfPart; // per part the pair whose legs or hips it belongs to, -1 for none

    private JoinedLegs(Pair[] pairs, int[] pairOfPart) {
        this.pairs = pairs;
        this.pairOfPart = pairOfPart;
    }

    /**
     * The joined legs of a map over its picture ({@code argb}: straight ARGB, row by row); {@code box}:
     * per part the box {x0, y0, x1, y1} (inclusive) of its own pixels, null for an empty part.
     */
    static JoinedLegs of(PartMap map, int[] argb, int[][] box) {
        PartGroups g = map.groups();
        int n = g.partCount();
        int[] pairOf = new int[n];
        java.util.Arrays.fill(pairOf, -1);
        List<Pair> found = new ArrayList<>();
        for (int p = 0; p < n; p++) {
            for (int q = p + 1; q < n && pairOf[p] < 0; q++) {
                if (pairOf[q] < 0 && Crotch.siblings(map.labels(), map.width(), map.height(), p, q, g, box)) {
                    Pair pair = new Pair(map, argb, box, p, q);
                    for (int r = 0; r < n; r++) {
                        if (pairOf[r] < 0 && pair.side(g, r) >= 0) {
                            pairOf[r] = found.size();
                        }
                    }
                    found.add(pair);
                }
            }
        }
        return new JoinedLegs(found.toArray(new Pair[0]), pairOf);
    }

    /** The pair whose legs are parts p and q (either order), null if they are not such legs. */
    Pair pair(int p, int q) {
        if (p < 0 || p >= pairOfPart.length || pairOfPart[p] < 0) {
            return null;
        }
        Pair pair = pairs[pairOfPart[p]];
        return (pair.a == p && pair.b == q) || (pair.a == q && pair.b == p) ? pair : null;
    }

    /**
     * True when parts p and q belong to different legs of a pair and (x, y) lies below its crotch
     * line: there the legs are drawn apart, and p does not continue under q.
     */
    boolean apart(PartGroups g, int p, int q, double x, double y) {
        if (q < 0 || pairOfPart[p] < 0 || pairOfPart[p] != pairOfPart[q]) {
            return false;
        }
        Pair pair = pairs[pairOfPart[p]];
        int sp = pair.side(g, p), sq = pair.side(g, q);
        return pair.joined && sp + sq == 1 && pair.depth(x, y) > pair.crotch;
    }

    /**
     * Blends, in {@code row} (one vertex of part p at (x, y): its weights by bone, summing to 1), the
     * garment's weights in by how much they apply there; p must be a part of the legs or their hips
     * for any change. {@code scratch}: as long as row, overwritten.
     */
    void blend(PartGroups g, int p, double x, double y, double[] row, double[] scratch) {
        if (pairOfPart[p] < 0) {
            return;
        }
        Pair pair = pairs[pairOfPart[p]];
        double z = pair.zone(pair.depth(x, y));
        if (z <= 0) {
            return;
        }
        java.util.Arrays.fill(scratch, 0);
        pair.weights(x, y, 1, scratch);
        for (int b = 0; b < row.length; b++) {
            row[b] = (1 - z) * row[b] + z * scratch[b];
        }
    }

    /** Number of pairs of legs. */
    int pairCount() {
        return pairs.length;
    }

    /** Pair k (for tests and the crotch fill). */
    Pair pair(int k) {
        return pairs[k];
    }

    /** A part's bones and those of the parts below it. */
    private static int[] chain(PartGroups g, int first) {
        List<Integer> bones = new ArrayList<>();
        for (int q = 0; q < g.partCount(); q++) {
            for (int r = q; r >= 0; r = g.parentPart(r)) {
                if (r == first) {
                    for (int b : g.bones(q)) {
                        bones.add(b);
                    }
                    break;
                }
            }
        }
        return bones.stream().mapToInt(Integer::intValue).toArray();
    }

    static double smooth(double t) {
        double c = Math.max(0, Math.min(1, t));
        return c * c * (3 - 2 * c);
    }

}
