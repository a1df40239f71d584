package org.posegen.parts;

import java.util.Arrays;

/**
 * Gives a region drawn over a limb to the limb it hangs from. Long hair falling in front of the
 * shoulders is one colour region (connected cells off the drawn lines, {@link ForeignPieces#flat},
 * within {@link PartMapper#EDGE_THRESHOLD} in colour of the cell the region was found from) that the growth from the bones cuts among the head, the
 * body and the arms whose bones run under it; the arms' share of it would ride up with the raised
 * arms. A region that is not made of lines (at least {@link #DEEP_SHARE} of its cells lie deeper than the
 * widest drawn line inside it: not the outlines, joined where they meet, nor a stroke) and holds at least {@link #MIN_SHARE} of its cells in a limb part q whose bones do not run through
 * it (it holds less than {@link ForeignPieces#BONE_SHARE} of the deepest cells along them,
 * {@link ForeignPieces#deepestCells}: the head's bones lie in the face, not in the hair),
 * and also cells of a limb unrelated to q (neither q's nor hanging from q nor carrying it: an arm
 * beside the head) hangs from q when a bone of such a limb runs through it (the hair lies over the
 * arm), and from the part both limbs hang from (the body) when none does (a bag worn on the hip that
 * the hand rests on and the thigh runs behind): all its cells go to that part, and so do the cells of
 * its drawn outline that a limb unrelated to it held (the outline of hair lying over a sleeve is the
 * hair's). A region through
 * which a bone of each limb runs is shared (a shirt of one colour with its sleeves, trousers round
 * both legs) and stays as cut. Works on the part map's padded cell grid; allocates per call, on the
 * calling thread.
 */
final class HangingRegions {
    /** A limb holding at least this share of a region its bones do not run through is where the region hangs from. */
    static final double MIN_SHARE = 0.1;

    /** A region with fewer than this share of its cells deeper than the widest drawn line is made of lines (the outlines, joined where they meet). */
    static final double DEEP_SHARE = 0.25;

    /** A limb keeps at least this share of its cells outside a region that would be taken from it. */
    static final double KEEP = 0.3;

    private HangingRegions() {
    }

    /**
     * Relabels the hanging regions in {@code label} (per padded cell, {@link PartMap#NONE} outside)
     * and returns per padded cell true where a cell was given to the part it hangs from.
     *
     * @param seg   the bones as segments, {x0, y0, x1, y1} per bone (as seeded: {@link LimbTips#trimmed})
     * @param ink   the widest drawn line, in cells
     */
    static boolean[] apply(PartGrid g, short[] label, PartGroups groups, double[] seg, int ink) {
        int n = label.length, s = g.stride, parts = groups.partCount();
        int[] depth = ForeignPieces.depth(g);
        int[][] boneCells = new int[groups.rig().boneCount()][];
        for (int b = 0; b < boneCells.length; b++) {
            boneCells[b] = ForeignPieces.deepestCells(g, depth, seg, b);
        }
        int[] region = new int[n];
        Arrays.fill(region, -1);
        boolean[] given = new boolean[n];
        int[] queue = new int[n];
        int[] count = new int[parts];
        int[] step = {1, -1, s, -s};
        int regions = 0;
        int[] area = new int[parts];
        for (short l : label) {
            if (l >= 0) {
                area[l]++;
            }
        }
        for (int start = 0; start < n; start++) {
            if (region[start] >= 0 || label[start] < 0 || !ForeignPieces.flat(g, start)) {
                continue;
            }
            int id = regions++, head = 0, tail = 0;
            queue[tail++] = start;
            region[start] = id;
            int deep = 0;
            Arrays.fill(count, 0);
            while (head < tail) {
                int u = queue[head++];
                deep += depth[u] > ink * Chamfer.UNIT ? 1 : 0;
                if (label[u] >= 0) {
                    count[label[u]]++;
                }
                for (int d : step) {
                    int v = u + d;
                    if (region[v] < 0 && ForeignPieces.flat(g, v) && PartMapper.colourStep(g.colour[start], g.colour[v]) == 0) {
                        region[v] = id;
                        queue[tail++] = v;
                    }
                }
            }
            int q = deep >= DEEP_SHARE * tail ? hangsFrom(groups, count, tail, area, boneCells, region, id) : -1;
            if (q < 0) {
                continue;
            }
            for (int k = 0; k < tail; k++) {
                label[queue[k]] = (short) q;
                given[queue[k]] = true;
            }
            takeOutline(g, label, groups, q, queue, tail, ink, given);
        }
        return given;
    }

    /**
     * The part the region {@code id} hangs from (the class comment), or -1 when it stays as cut;
     * {@code count}: its cells per part, {@code size} in all.
     */
    private static int hangsFrom(PartGroups groups, int[] count, int size, int[] area, int[][] boneCells, int[] region, int id) {
        int best = -1;
        for (int q = 1; q < count.length; q++) {
            if (count[q] >= MIN_SHARE * size && (best < 0 || count[q] > count[best])
                    && boneShare(groups, q, boneCells, region, id) < ForeignPieces.BONE_SHARE) {
                best = q;
            }
        }
        if (best < 0) {
            return -1;
        }
        int common = best;
        boolean unrelated = false, crossed = false;
        for (int p = 1; p < count.length; p++) {
            if (count[p] > 0 && !related(groups, p, best)) {
                if (count[p] < MIN_SHARE * size) {
                    continue; // a few cells the growth gave a limb beside it
                }
                unrelated = true;
                crossed |= boneShare(groups, p, boneCells, region, id) >= ForeignPieces.BONE_SHARE;
                while (common > 0 && !ForeignPieces.inLimb(groups, p, common)) {
                    common = groups.parentPart(common);
                }
            }
        }
        int target = crossed ? best : common;
        for (int p = 1; p < count.length; p++) {
            if (count[p] > 0 && p != target && count[p] > (1 - KEEP) * area[p]) {
                return -1; // the region is most of that limb: it is the limb, not something drawn over it
            }
        }
        return unrelated ? target : -1;
    }

    /** Of the deepest cells along all of part q's bones ({@link ForeignPieces#deepestCells}), the share in region {@code id}. */
    private static double boneShare(PartGroups groups, int q, int[][] boneCells, int[] region, int id) {
        int in = 0, all = 0;
        for (int b : groups.bones(q)) {
            for (int c : boneCells[b]) {
                in += region[c] == id ? 1 : 0;
            }
            all += boneCells[b].length;
        }
        return all == 0 ? 0 : (double) in / all;
    }

    /**
     * Gives q the cells of the region's drawn outline held by a limb unrelated to q: its cells on a line
     * next to the region (the line's near rim) and the {@link PartMapper#isDark dark} cells within twice
     * {@code ink} steps of it through dark cells (the line itself, not the far rim, which is the fill of
     * whatever lies beyond).
     */
    private static void takeOutline(PartGrid g, short[] label, PartGroups groups, int q, int[] cells, int size, int ink,
                                    boolean[] given) {
        int s = g.stride;
        int[] step = {1, -1, s, -s};
        java.util.HashMap<Integer, Integer> dist = new java.util.HashMap<>();
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        for (int k = 0; k < size; k++) {
            dist.put(cells[k], 0);
            queue.add(cells[k]);
        }
        while (!queue.isEmpty()) {
            int u = queue.poll(), du = dist.get(u);
            if (du >= 2 * ink) {
                continue;
            }
            for (int d : step) {
                int v = u + d;
                boolean nearRim = du == 0 && !ForeignPieces.flat(g, v);
                if (!g.opaque[v] || dist.containsKey(v) || !nearRim && !PartMapper.isDark(g.colour[v])) {
                    continue;
                }
                dist.put(v, du + 1);
                queue.add(v);
                int l = label[v];
                if (l > 0 && l != q && !related(groups, l, q)) {
                    label[v] = (short) q;
                    given[v] = true;
                }
            }
        }
    }

    /** True when limb parts p and q are one limb: the same part, or one hangs (through others) from the other. */
    static boolean related(PartGroups groups, int p, int q) {
        return ForeignPieces.inLimb(groups, p, q) || ForeignPieces.inLimb(groups, q, p);
    }
}
