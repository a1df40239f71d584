package org.posegen.parts;

import java.util.BitSet;

import org.posegen.skeleton.BoneData;

/**
 * The cloth between two limbs that leave their parent part side by side (the thighs under the
 * hips): a part continues under such a sibling drawn in front of it, over the sibling's pixels
 * above the crotch line and on its own side of the sibling's bone, as a rigger paints the back
 * thigh's trousers on into the crotch. When the legs spread or stride, the wedge that opens between
 * the thighs then shows the back leg's cloth instead of the background.
 *
 * <p>Two parts are such siblings when they hang off the same part, touch along at least
 * {@link #MIN_CONTACT} pixels, their first bones point within {@link #MAX_TURN} degrees of each
 * other and their joints lie closer together than either bone is long (two arms or an arm and a
 * leg are not). The crotch line is {@link JoinedLegs}': where the legs are drawn apart (for a skirt
 * its hem, for trousers the top of the gap or of the line between the legs). Picture pixels; stateless.
 */
final class Crotch {
    /** Touching 4-neighbour pixel pairs two siblings need (fewer: they only brush). */
    static final int MIN_CONTACT = 8;
    /** Largest angle between the siblings' first bones, in degrees. */
    static final double MAX_TURN = 60;

    private Crotch() {
    }

    /**
     * True when parts p and q are such siblings (see the class comment); {@code box}: per part the
     * box {x0, y0, x1, y1} (inclusive) of its own pixels, null for an empty part.
     */
    static boolean siblings(short[] label, int w, int h, int p, int q, PartGroups groups, int[][] box) {
        int parent = groups.parentPart(p);
        if (p == q || parent < 0 || groups.parentPart(q) != parent || box[p] == null || box[q] == null) {
            return false;
        }
        BoneData a = groups.rig().bone(groups.firstBone(p)), b = groups.rig().bone(groups.firstBone(q));
        double ax = a.endX() - a.startX(), ay = a.endY() - a.startY(), bx = b.endX() - b.startX(), by = b.endY() - b.startY();
        double la = Math.hypot(ax, ay), lb = Math.hypot(bx, by);
        return la > 0 && lb > 0 && (ax * bx + ay * by) / (la * lb) >= Math.cos(Math.toRadians(MAX_TURN))
                && Math.hypot(b.startX() - a.startX(), b.startY() - a.startY()) < Math.min(la, lb)
                && contact(label, w, h, (short) p, (short) q, box[p]) >= MIN_CONTACT;
    }

    /**
     * Marks in {@code out} (picture pixel indices) the pixels part p continues under between the
     * legs: pixels of a sibling drawn in front of it, fully opaque, above the crotch line of the two
     * ({@link JoinedLegs}) and on p's side of the sibling's bone. Returns that sibling (the first,
     * should there be several), -1 for none. {@code box}: per part the box {x0, y0, x1, y1}
     * (inclusive) of its own pixels, null for an empty part; only those boxes are scanned, not the
     * whole picture per pair of parts.
     */
    static int mark(short[] label, int w, short p, PartGroups groups, int maxAlpha, int[] argb, int[][] box,
                    JoinedLegs legs, BitSet out) {
        int found = -1;
        for (int q = 0; q < groups.partCount(); q++) {
            JoinedLegs.Pair pair = legs.pair(p, q);
            if (pair == null || groups.drawRank(q) < groups.drawRank(p)) {
                continue;
            }
            BoneData a = groups.rig().bone(groups.firstBone(p)), b = groups.rig().bone(groups.firstBone(q));
            double bx = b.endX() - b.startX(), by = b.endY() - b.startY();
            // p's side of q's bone: the side q's joint sees p's joint on
            double side = Math.signum(bx * (a.startY() - b.startY()) - by * (a.startX() - b.startX()));
            for (int y = box[q][1]; y <= box[q][3]; y++) {
                for (int x = box[q][0]; x <= box[q][2]; x++) {
                    int i = y * w + x;
                    if (label[i] != q || !PartLayers.coverable(i, p, label, groups, maxAlpha, argb)) {
                        continue;
                    }
                    double cx = x + 0.5, cy = y + 0.5;
                    if (pair.depth(cx, cy) < pair.crotch && Math.signum(bx * (cy - b.startY()) - by * (cx - b.startX())) == side) {
                        out.set(i);
                        found = found < 0 ? q : found;
                    }
                }
            }
        }
        return found;
    }

    /**
     * Number of 4-neighbour pixel pairs with one pixel in part p and the other in part q; every such
     * pair starts within a pixel of p's box {@code boxP}.
     */
    private static int contact(short[] label, int w, int h, short p, short q, int[] boxP) {
        int n = 0;
        for (int y = Math.max(0, boxP[1] - 1); y <= Math.min(h - 1, boxP[3]); y++) {
            for (int x = Math.max(0, boxP[0] - 1); x <= Math.min(w - 1, boxP[2]); x++) {
                int l = label[y * w + x];
                if (l != p && l != q) {
                    continue;
                }
                int o = l == p ? q : p;
                n += (x + 1 < w && label[y * w + x + 1] == o ? 1 : 0) + (y + 1 < h && label[(y + 1) * w + x] == o ? 1 : 0);
            }
        }
        return n;
    }

    /** Even-odd test of (x, y) against a polygon of {x, y} corners. */
    static boolean inside(double[][] poly, double x, double y) {
        boolean in = false;
        for (int i = 0, j = poly.length - 1; i < poly.length; j = i++) {
            if ((poly[i][1] > y) != (poly[j][1] > y)
                    && x < (poly[j][0] - poly[i][0]) * (y - poly[i][1]) / (poly[j][1] - poly[i][1]) + poly[i][0]) {
                in = !in;
            }
        }
        return in;
    }
}
