package org.posegen.parts;

import java.util.Arrays;

/**
 * Gives back what a limb grew into from the side: a hand laid on the hip reaches over its own
 * outline into the trousers and the belt, and whatever the growth gave it there would ride up with
 * the raised arm. A flat piece of a part that hangs off another limb (a forearm with its hand, a
 * shin with its foot) is a run of its cells connected without crossing a drawn line
 * ({@link LimbReach#onLine}, which a colour step of {@link PartMapper#INK_EDGE} also makes). A piece
 * with no cell farther than the widest drawn line from every line is the inside of a line and stays
 * (the outlines pass decides the lines). Any other piece whose flat region runs on, across its rim,
 * into more cells of parts outside the limb (the body, a leg) than of the limb itself (the part and
 * the parts it hangs from) goes to the outside part that holds most of that rim, unless one of the
 * part's bones runs through it (the piece holds at least {@link #BONE_SHARE} of the cells along the
 * bone that lie at least half as deep inside their flat region as the bone's deepest: a sleeve
 * drawn in one colour with the coat it lies on stays the forearm's) and the outside part holds less
 * than {@link #ENCLOSED} of the piece's rim (a fitted hand bone that starts on the belt beside the
 * drawn wrist does not keep the belt), or the part is a seamless limb ({@link LimbReach#seamless}:
 * a forearm of the shirt's colour over the shirt, which its reach already holds to its width), or the
 * piece is at least {@link #MOST} of its part and the outside part is another limb, not one it hangs
 * from (a shin drawn touching the other one along its whole length, the line between them too faint
 * to part their flat regions: the other shin holds most of its rim, and it is still the shin; a
 * forearm hidden behind the back, whose part is a piece of the body, still goes to the body). Works on the part map's padded cell grid; allocates per call,
 * on the calling thread.
 */
final class ForeignPieces {
    /** A piece holding at least this share of its part's bone cells is the limb itself and stays. */
    static final double BONE_SHARE = 0.25;

    /** A piece whose rim runs into another part's flat region for at least this share is that region's, whatever bone crosses it. */
    static final double ENCLOSED = 0.75;

    /** A piece holding a bone of its part and at least this share of the part's cells is the limb itself, however enclosed. */
    static final double MOST = 0.5;

    private ForeignPieces() {
    }

    /**
     * Relabels the foreign pieces in {@code label} (per padded cell, {@link PartMap#NONE} outside)
     * and returns per padded cell true where a piece was given back.
     *
     * @param seg   the bones as segments, {x0, y0, x1, y1} per bone (as seeded: {@link LimbTips#trimmed})
     * @param ink   the widest drawn line, in cells
     * @param reach the parts' reach: a seamless limb ({@link LimbReach#seamless}) keeps a piece its bone runs through
     */
    static boolean[] giveBack(PartGrid g, short[] label, PartGroups groups, double[] seg, int ink, LimbReach reach) {
        int n = label.length, s = g.stride;
        int[] depth = depth(g);
        boolean[] core = new boolean[n];
        for (int i = 0; i < n; i++) {
            core[i] = depth[i] > ink * Chamfer.UNIT;
        }
        int[] piece = new int[n];
        Arrays.fill(piece, -1);
        boolean[] given = new boolean[n];
        int[] queue = new int[n];
        int[] votes = new int[groups.partCount()];
        int[] step = {1, -1, s, -s};
        int pieces = 0;
        int[][] boneCells = new int[groups.rig().boneCount()][];
        for (int b = 0; b < boneCells.length; b++) {
            boneCells[b] = deepestCells(g, depth, seg, b);
        }
        int[] size = new int[groups.partCount()];
        for (short l : label) {
            size[Math.max(0, l)]++;
        }
        for (int start = 0; start < n; start++) {
            int p = label[start];
            if (p <= 0 || groups.parentPart(p) <= 0 || piece[start] >= 0 || !flat(g, start)) {
                continue;
            }
            int id = pieces++, head = 0, tail = 0;
            queue[tail++] = start;
            piece[start] = id;
            boolean deep = false;
            int rim = 0;
            Arrays.fill(votes, 0);
            while (head < tail) {
                int u = queue[head++];
                deep |= core[u];
                for (int d : step) {
                    int v = u + d;
                    if (label[v] != p || piece[v] >= 0 && piece[v] != id) {
                        rim++;
                    }
                    if (!flat(g, v)) {
                        continue; // a line, a colour step (both sides count as on a line) or the background
                    }
                    if (label[v] == p) {
                        if (piece[v] < 0) {
                            piece[v] = id;
                            queue[tail++] = v;
                        }
                    } else if (label[v] >= 0) {
                        votes[label[v]]++; // the flat region runs on into another part here
                    }
                }
            }
            if (!deep) {
                continue; // the inside of a line
            }
            int own = 0, best = -1;
            for (int q = 0; q < votes.length; q++) {
                if (inLimb(groups, p, q)) {
                    own += votes[q];
                } else if (votes[q] > 0 && (best < 0 || votes[q] > votes[best])) {
                    best = q;
                }
            }
            int foreign = 0;
            for (int q = 0; q < votes.length; q++) {
                foreign += inLimb(groups, p, q) ? 0 : votes[q];
            }
            boolean bone = holdsABone(groups, p, boneCells, piece, id);
            if (best >= 0 && foreign > own && (!bone || (foreign >= ENCLOSED * rim && !reach.seamless(p)
                    && (tail < MOST * size[p] || hangsFrom(groups, p, best))))) {
                for (int k = 0; k < tail; k++) {
                    label[queue[k]] = (short) best;
                    given[queue[k]] = true;
                }
            }
        }
        return given;
    }

    /** True when the piece {@code id} holds at least {@link #BONE_SHARE} of the deepest cells along one of part p's bones. */
    static boolean holdsABone(PartGroups groups, int p, int[][] boneCells, int[] piece, int id) {
        for (int b : groups.bones(p)) {
            int in = 0;
            for (int c : boneCells[b]) {
                in += piece[c] == id ? 1 : 0;
            }
            if (in > 0 && in >= BONE_SHARE * boneCells[b].length) {
                return true;
            }
        }
        return false;
    }

    /**
     * The distinct cells bone b's segment passes through that lie at least half as deep inside their
     * flat region as its deepest one (where the bone runs through the drawn limb, not along its outline).
     */
    static int[] deepestCells(PartGrid g, int[] depth, double[] seg, int b) {
        double ax = seg[4 * b], ay = seg[4 * b + 1], bx = seg[4 * b + 2], by = seg[4 * b + 3];
        int steps = Math.max(1, (int) Math.ceil(2 * Math.hypot(bx - ax, by - ay) / g.factor));
        java.util.LinkedHashSet<Integer> cells = new java.util.LinkedHashSet<>();
        int deepest = 0;
        for (int k = 0; k <= steps; k++) {
            double t = (double) k / steps;
            int cx = (int) Math.floor((ax + t * (bx - ax)) / g.factor), cy = (int) Math.floor((ay + t * (by - ay)) / g.factor);
            if (cx >= 0 && cy >= 0 && cx < g.width && cy < g.height && flat(g, g.index(cx, cy))) {
                cells.add(g.index(cx, cy));
                deepest = Math.max(deepest, depth[g.index(cx, cy)]);
            }
        }
        int floor = deepest / 2;
        return cells.stream().mapToInt(Integer::intValue).filter(c -> depth[c] >= floor).toArray();
    }

    /** Per padded cell of {@code g} the chamfer distance ({@link Chamfer#UNIT} per cell) to the nearest cell not {@link #flat}. */
    static int[] depth(PartGrid g) {
        int n = g.opaque.length;
        boolean[] site = new boolean[n];
        for (int i = 0; i < n; i++) {
            site[i] = !flat(g, i);
        }
        return Chamfer.distance(g.stride, n / g.stride, site);
    }

    /** An opaque cell off every drawn line. */
    static boolean flat(PartGrid g, int i) {
        return g.opaque[i] && !LimbReach.onLine(g, i);
    }

    /** True when part q is one the limb p hangs from, the body part (0) included (not another limb beside it). */
    private static boolean hangsFrom(PartGroups groups, int p, int q) {
        return q == 0 || q != p && inLimb(groups, p, q);
    }

    /** True when part q is p or a part the limb p hangs from (up to the body part, not included). */
    static boolean inLimb(PartGroups groups, int p, int q) {
        for (int r = p; r > 0; r = groups.parentPart(r)) {
            if (r == q) {
                return true;
            }
        }
        return false;
    }
}
