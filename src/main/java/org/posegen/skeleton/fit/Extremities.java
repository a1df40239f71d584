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

    /** One limb end: its cell and how far its branch stands out beyond the body, in cells. */
    record End(int cell, double reach) {
    }

    /** The five ends of a biped, as cells. */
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

    /** @throws FitException when the ends do not make a biped */
    static Ends match(List<End> ends, WorkMask m) {
        if (ends.size() < 5) {
            throw new FitException("no recognisable biped: the silhouette has " + ends.size()
                    + " limb end(s), and a head, two hands and two feet are needed");
        }
        List<End> rest = new ArrayList<>(ends);
        rest.sort((a, b) -> Integer.compare(b.cell / m.w, a.cell / m.w)); // lowest first
        End f1 = rest.remove(0), f2 = rest.remove(0);
        double sumX = 0, cnt = 0;
        int top = m.h;
        for (int i = 0; i < m.in.length; i++) {
            if (m.in[i]) {
                sumX += i % m.w;
                cnt++;
                top = Math.min(top, i / m.w);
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
        if (left == null || right == null) {
            throw new FitException("no recognisable biped: no arm found on the picture's " + (left == null ? "left" : "right")
                    + " of the head");
        }
        boolean f1Left = f1.cell % m.w <= f2.cell % m.w;
        return new Ends(head.cell, left.cell, right.cell, f1Left ? f1.cell : f2.cell, f1Left ? f2.cell : f1.cell, ends.size());
    }
}
