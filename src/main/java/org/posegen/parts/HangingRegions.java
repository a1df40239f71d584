package org.posegen.parts;

import java.util.Arrays;

/**
 * Gives a region drawn over a limb to the part it hangs from. Long hair falling in front of the
 * shoulders is one colour region (connected cells off the drawn lines, {@link ForeignPieces#flat},
 * within {@link PartMapper#EDGE_THRESHOLD} in colour of the cell the region was found from) that the
 * growth from the bones cuts among the head, the body and the arms whose bones run under it; the
 * arms' share of it would ride up with the raised arms.
 *
 * <p>Only a region that is not made of lines counts (at least {@link #DEEP_SHARE} of its cells lie
 * deeper than the widest drawn line inside it: not the outlines, joined where they meet, nor a
 * stroke) and that is not {@link PartMapper#isDark dark} (a dark fill beside dark lines cannot be
 * told from them). It hangs from a limb part q that holds at least {@link #MIN_SHARE} of its cells
 * (and a square twice the widest line: less is a rim)
 * while q's bones do not run through it (it holds less than {@link ForeignPieces#BONE_SHARE} of the
 * deepest cells along them, {@link ForeignPieces#deepestCells}: the head's bones lie in the face, not
 * in the hair), when a limb unrelated to q (neither q nor hanging from q nor carrying it: an arm beside
 * the head) holds as much of it too and a bone of such a limb runs through it (the hair lies over the
 * arm); when no bone of theirs does, it hangs from the part both limbs hang from (a bag worn on the
 * hip that the hand rests on and the thigh runs behind goes to the body). All its cells go to that
 * part, and so do the cells of its drawn outline that an unrelated limb held (the outline of hair
 * lying over a sleeve is the hair's). Never when the region is most of a limb that would lose it
 * (it keeps {@link #KEEP} of its cells outside), nor when a bone of q runs through the region too:
 * then it is shared (a shirt of one colour with its sleeves, trousers round both legs) and stays as
 * cut. Works on the part map's padded cell grid; allocates per call, on the calling thread.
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
        int[] order = new int[n]; // every region's cells, region after region
        java.util.List<int[]> found = new java.util.ArrayList<>(); // per region {offset in order, size}
        java.util.BitSet lines = new java.util.BitSet(); // regions made of lines
        java.util.BitSet dark = new java.util.BitSet(); // dark regions (a dark fill cannot be told from the lines beside it)
        int[] step = {1, -1, s, -s};
        int filled = 0;
        for (int start = 0; start < n; start++) {
            if (region[start] >= 0 || label[start] < 0 || !ForeignPieces.flat(g, start)) {
                continue;
            }
            int id = found.size(), head = filled, tail = filled;
            order[tail++] = start;
            region[start] = id;
            int deep = 0;
            while (head < tail) {
                int u = order[head++];
                deep += depth[u] > ink * Chamfer.UNIT ? 1 : 0;
                for (int d : step) {
                    int v = u + d;
                    if (region[v] < 0 && ForeignPieces.flat(g, v) && PartMapper.colourStep(g.colour[start], g.colour[v]) == 0) {
                        region[v] = id;
                        order[tail++] = v;
                    }
                }
            }
            found.add(new int[]{filled, tail - filled});
            lines.set(id, deep < DEEP_SHARE * (tail - filled));
            dark.set(id, PartMapper.isDark(g.colour[start]));
            filled = tail;
        }
        int[] area = new int[parts];
        for (short l : label) {
            if (l >= 0) {
                area[l]++;
            }
        }
        boolean[] given = new boolean[n];
        int[] count = new int[parts];
        for (int id = 0; id < found.size(); id++) {
            int from = found.get(id)[0], size = found.get(id)[1];
            if (lines.get(id) || dark.get(id)) {
                continue;
            }
            Arrays.fill(count, 0);
            for (int k = from; k < from + size; k++) {
                if (label[order[k]] >= 0) {
                    count[label[order[k]]]++;
                }
            }
            int q = hangsFrom(groups, count, size, Math.max(MIN_SHARE * size, 4.0 * ink * ink), area, boneCells, region, id);
            if (q < 0) {
                continue;
            }
            for (int k = from; k < from + size; k++) {
                label[order[k]] = (short) q;
                given[order[k]] = true;
            }
            takeOutline(g, label, groups, q, Arrays.copyOfRange(order, from, from + size), region, lines, ink, given);
        }
        return given;
    }

    /**
     * The part the region {@code id} hangs from (the class comment), or -1 when it stays as cut;
     * {@code count}: its cells per part, {@code size} in all; a limb counts from {@code least} cells.
     */
    private static int hangsFrom(PartGroups groups, int[] count, int size, double least, int[] area, int[][] boneCells, int[] region, int id) {
        int best = -1;
        for (int q = 1; q < count.length; q++) {
            if (count[q] >= least && (best < 0 || count[q] > count[best])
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
                if (count[p] < least) {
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
     * next to the region (the line's near rim) and, within twice {@code ink} steps of it, the dark cells
     * of regions made of lines (the line itself; not the far rim, which is the fill of whatever lies
     * beyond, nor a dark fill such as black trousers).
     */
    private static void takeOutline(PartGrid g, short[] label, PartGroups groups, int q, int[] cells, int[] region,
                                    java.util.BitSet lines, int ink, boolean[] given) {
        int size = cells.length;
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
                boolean flat = ForeignPieces.flat(g, v), inLine = flat ? region[v] >= 0 && lines.get(region[v]) && PartMapper.isDark(g.colour[v]) : du == 0;
                if (!g.opaque[v] || dist.containsKey(v) || !inLine) {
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
