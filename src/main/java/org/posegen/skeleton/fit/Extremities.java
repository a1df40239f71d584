package org.posegen.skeleton.fit;

import java.util.ArrayList;
import java.util.List;

/**
 * The limb ends of a silhouette, found by growing a pruned medial skeleton one branch at a time:
 * the cell farthest (inside the silhouette) from the skeleton so far starts the next branch, which
 * follows the medial path back to the skeleton, for as long as the new branch stands out beyond
 * the width of the body where it joins (shorter ones are bumps of the outline, not limbs). Then
 * the ends are matched to the biped: the two lowest are the feet, the one nearest the body's
 * vertical middle and top is the head, and the strongest on each side of it are the hands.
 */
final class Extremities {
    /** A branch must stand out this fraction of the character's height beyond the body to count. */
    static final double MIN_BRANCH = 0.05;
    static final int MAX_ENDS = 12;
    /** A foot's end lies below this fraction of the character's height from its top. */
    static final double FEET = 0.8;

    /** One limb end: its cell and how far its branch stands out beyond the body, in cells. */
    record End(int cell, double reach) {
    }

    /** The five ends of a biped, as cells; -1 for a hand or second foot the silhouette does not show apart. */
    record Ends(int head, int handL, int handR, int footL, int footR, int found) {
    }

    private Extremities() {
    }

    static List<End> find(WorkMask m, float[] inside, Geodesics g, double height) {
        int n = m.in.length;
        int start = 0;
        for (int i = 1; i < n; i++) {
            if (inside[i] > inside[start]) {
                start = i;
            }
        }
        if (!m.in[start]) {
            throw new FitException("no recognisable biped: the silhouette is too thin for a body with limbs"
                    + " (nothing of it is left at the fitting's working resolution)");
        }
        g.clear();
        g.seed(new int[]{start});
        int e1 = g.farthest();
        if (e1 < 0) {
            throw new FitException("no recognisable biped: the silhouette has no extent to fit limbs to");
        }
        g.clear();
        g.seed(new int[]{e1});
        boolean[] tree = new boolean[n];
        tree[e1] = true;
        List<End> ends = new ArrayList<>();
        while (ends.size() < MAX_ENDS) {
            int p = g.farthest();
            if (p < 0 || tree[p]) {
                break;
            }
            double reach = g.dist[p] - inside[g.source[p]];
            if (reach < MIN_BRANCH * height) {
                break;
            }
            int[] path = g.descend(p);
            if (ends.isEmpty()) {
                ends.add(new End(e1, reach));
            }
            ends.add(new End(p, reach));
            for (int c : path) {
                tree[c] = true;
            }
            g.seed(path);
        }
        return ends;
    }

    /**
     * Matches the ends to the biped. A hand not found is -1 (an arm drawn along the body), and so is
     * {@code footR} when only one end lies low enough to be a foot (legs drawn together).
     *
     * @throws FitException when the ends show no head above a foot
     */
    static Ends match(List<End> ends, WorkMask m, double top, double height) {
        if (ends.size() < 2) {
            throw new FitException("no recognisable biped: the silhouette has " + ends.size()
                    + " limb end(s), and a head, two hands and two feet are needed");
        }
        List<End> rest = new ArrayList<>(ends);
        rest.sort((a, b) -> Integer.compare(b.cell / m.w, a.cell / m.w)); // lowest first
        double feetFrom = top + FEET * height;
        if (rest.get(0).cell / m.w < feetFrom) {
            throw new FitException("no recognisable biped: no limb end in the lowest fifth of the silhouette to stand on (of "
                    + ends.size() + " limb end(s))");
        }
        End f1 = rest.remove(0);
        End f2 = rest.get(0).cell / m.w >= feetFrom && rest.size() > 1 ? rest.remove(0) : null;
        double sumX = 0, cnt = 0;
        for (int i = 0; i < m.in.length; i++) {
            if (m.in[i]) {
                sumX += i % m.w;
                cnt++;
            }
        }
        double cx = sumX / cnt;
        End head = null;
        double best = Double.MAX_VALUE;
        for (End e : rest) {
            double score = Math.abs(e.cell % m.w - cx) + 0.5 * (e.cell / m.w - top);
            if (score < best) {
                best = score;
                head = e;
            }
        }
        if (head == null) {
            throw new FitException("no recognisable biped: the silhouette has " + ends.size()
                    + " limb end(s), and a head, two hands and two feet are needed");
        }
        rest.remove(head);
        int hx = head.cell % m.w;
        End left = null, right = null;
        for (End e : rest) {
            if (e.cell % m.w < hx) {
                if (left == null || e.reach > left.reach) {
                    left = e;
                }
            } else if (e.cell % m.w > hx) {
                if (right == null || e.reach > right.reach) {
                    right = e;
                }
            }
        }
        int footL = f1.cell, footR = -1;
        if (f2 != null) {
            boolean f1Left = f1.cell % m.w <= f2.cell % m.w;
            footL = f1Left ? f1.cell : f2.cell;
            footR = f1Left ? f2.cell : f1.cell;
        }
        return new Ends(head.cell, left == null ? -1 : left.cell, right == null ? -1 : right.cell, footL, footR, ends.size());
    }
}
