package org.posegen.parts;

/**
 * Drops the part of a limb the picture does not show. Hands held behind the back leave the
 * forearm's bones running behind the body, whose cells the body's part holds; all the forearm's part
 * gets is a sliver of the body's outline beside them, which flies off as a long thin line once the
 * arm moves. A limb part none of whose cells lies deeper than the widest drawn line inside its flat
 * region ({@link ForeignPieces#depth}: nothing but lines and the rims of fills) and whose bones run
 * behind parts drawn in front of it (bones of a larger draw order hold at least {@link #COVERED_SHARE}
 * of the opaque cells along its bones) is hidden: its cells are unlabelled, to be taken by the nearest
 * labelled cells. A limb drawn as a thin line (a stick figure's arm) holds the line its bones run
 * along, and a thin leg beside the other (of the same draw order) is not behind it: both stay. Works on the part map's padded cell grid; allocates per call, on the
 * calling thread.
 */
final class HiddenLimbs {
    /** A limb part whose bones run behind parts drawn in front of it for at least this share of their cells is behind them. */
    static final double COVERED_SHARE = 0.5;

    private HiddenLimbs() {
    }

    /**
     * Unlabels ({@link PartMap#NONE}) the cells of every hidden limb part in {@code label} (per padded cell).
     *
     * @param seg   the bones as segments, {x0, y0, x1, y1} per bone (as seeded: {@link LimbTips#trimmed})
     * @param ink   the widest drawn line, in cells
     * @return the number of parts dropped
     */
    static int apply(PartGrid g, short[] label, PartGroups groups, double[] seg, int ink) {
        int parts = groups.partCount();
        int[] depth = ForeignPieces.depth(g);
        boolean[] deep = new boolean[parts];
        int[] area = new int[parts];
        for (int i = 0; i < label.length; i++) {
            int l = label[i];
            if (l > 0) {
                area[l]++;
                deep[l] |= depth[i] > ink * Chamfer.UNIT;
            }
        }
        boolean[] hidden = new boolean[parts];
        int dropped = 0;
        for (int p = 1; p < parts; p++) {
            if (area[p] > 0 && !deep[p] && coveredShare(g, label, groups, seg, p) >= COVERED_SHARE) {
                hidden[p] = true;
                dropped++;
            }
        }
        if (dropped > 0) {
            for (int i = 0; i < label.length; i++) {
                if (label[i] > 0 && hidden[label[i]]) {
                    label[i] = PartMap.NONE;
                }
            }
        }
        return dropped;
    }

    /**
     * Of the distinct opaque cells part p's bones pass through, the share held by a part drawn in front
     * of it (its first bone's draw order larger than p's); 0 when they pass through none.
     */
    private static double coveredShare(PartGrid g, short[] label, PartGroups groups, double[] seg, int p) {
        java.util.HashSet<Integer> cells = new java.util.HashSet<>();
        int order = order(groups, p), covered = 0;
        for (int b : groups.bones(p)) {
            double ax = seg[4 * b], ay = seg[4 * b + 1], bx = seg[4 * b + 2], by = seg[4 * b + 3];
            int steps = Math.max(1, (int) Math.ceil(2 * Math.hypot(bx - ax, by - ay) / g.factor));
            for (int k = 0; k <= steps; k++) {
                double t = (double) k / steps;
                int cx = (int) Math.floor((ax + t * (bx - ax)) / g.factor), cy = (int) Math.floor((ay + t * (by - ay)) / g.factor);
                if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height) {
                    continue;
                }
                int i = g.index(cx, cy);
                if (g.opaque[i] && cells.add(i)) {
                    covered += label[i] >= 0 && order(groups, label[i]) > order ? 1 : 0;
                }
            }
        }
        return cells.isEmpty() ? 0 : (double) covered / cells.size();
    }

    private static int order(PartGroups groups, int p) {
        return groups.rig().bone(groups.firstBone(p)).order();
    }
}
