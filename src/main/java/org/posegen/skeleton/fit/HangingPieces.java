package org.posegen.skeleton.fit;

/**
 * Pieces of one figure that its drawing sets apart by a thin gap, as pictograms do (a leg under the
 * torso, a skirt under the chest, legs under the skirt, each parted from what it hangs from by a
 * white line): each such piece hangs from what lies just above it, so its top is joined to that by
 * filling the gap straight up, column by column, across the piece's whole top. A piece is joined when
 * at least half of its top's columns meet another piece within {@link #GAP} of the figure's height;
 * flat pieces (a shadow, a ground line) and small specks are left alone, and nothing is joined to a
 * piece wholly above the largest one: a floating head, joined by a neck from below, is
 * {@link WorkMask}'s. Analysis-grid cells; static.
 */
final class HangingPieces {
    /** The widest gap joined, as a fraction of the height of the largest piece. */
    static final double GAP = 0.04;
    /** Pieces smaller than this fraction of the largest one's area, or flatter than {@link #FLAT} of its height, are left alone. */
    static final double SMALLEST = 0.02, FLAT = 0.08;
    /** The most rounds of joining (a leg under a skirt under the chest takes two). */
    private static final int ROUNDS = 6;

    private HangingPieces() {
    }

    /**
     * Joins the hanging pieces of the figure whose coverage {@code cov} (0..1, {@code aw} x {@code ah}
     * cells, in at 0.5) shows, by setting the gaps' coverage to 1; the number of pieces joined.
     */
    static int join(float[] cov, int aw, int ah) {
        int joined = 0;
        for (int round = 0; round < ROUNDS; round++) {
            Components c = WorkMask.halfCovered(cov, aw, ah);
            if (c.count() < 2) {
                return joined;
            }
            int main = c.bySize()[0];
            int height = c.box[4 * main + 3] - c.box[4 * main + 1] + 1;
            int gap = (int) Math.ceil(GAP * height);
            int before = joined;
            for (int id = 1; id <= c.count(); id++) {
                if (significant(c, id, main, height) && bridge(c, id, main, height, gap, cov, aw)) {
                    joined++;
                }
            }
            if (joined == before) {
                return joined;
            }
        }
        return joined;
    }

    private static boolean significant(Components c, int id, int main, int height) {
        return c.area[id] >= SMALLEST * c.area[main] && c.box[4 * id + 3] - c.box[4 * id + 1] + 1 >= FLAT * height;
    }

    /**
     * Fills the gap above piece {@code id}'s top, column by column, up to another significant piece
     * reaching below the top of the largest piece {@code main}, within {@code gap} cells, when at least half of its top's columns (those whose topmost cell lies
     * within {@code gap} of its top row) meet one; true when it did.
     */
    private static boolean bridge(Components c, int id, int main, int height, int gap, float[] cov, int aw) {
        int x0 = c.box[4 * id], x1 = c.box[4 * id + 2], y0 = c.box[4 * id + 1], y1 = c.box[4 * id + 3];
        int[] from = new int[x1 - x0 + 1], to = new int[x1 - x0 + 1];
        int top = 0, met = 0;
        for (int x = x0; x <= x1; x++) {
            int y = y0;
            while (y <= y1 && c.label[y * aw + x] != id) {
                y++;
            }
            from[x - x0] = -1;
            if (y > Math.min(y1, y0 + gap)) {
                continue; // not on the piece's top
            }
            top++;
            for (int k = y - 1; k >= Math.max(0, y - 1 - gap); k--) {
                int l = c.label[k * aw + x];
                if (l == id) {
                    break;
                }
                if (l != 0) {
                    if (significant(c, l, main, height) && c.box[4 * l + 3] >= c.box[4 * main + 1]) { // not a head over the body
                        from[x - x0] = k + 1;
                        to[x - x0] = y - 1;
                        met++;
                    }
                    break;
                }
            }
        }
        if (top == 0 || 2 * met < top) {
            return false;
        }
        for (int x = x0; x <= x1; x++) {
            for (int y = from[x - x0]; from[x - x0] >= 0 && y <= to[x - x0]; y++) {
                cov[y * aw + x] = 1;
            }
        }
        return true;
    }
}
