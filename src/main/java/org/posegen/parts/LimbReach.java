package org.posegen.parts;

import org.posegen.math.Geometry;
import org.posegen.skeleton.SkeletonData;

/**
 * How far each part but the body part may grow from its bones: a limb is about as wide as it is
 * drawn, so its part may not reach farther from its bones than {@link #REACH} times its half width
 * plus {@link #MARGIN_FRACTION} of the rig's diagonal, nor back past its joint by more than its half
 * width or its joint's blend band (an upper leg does not climb over the belt above the hip, an upper
 * arm not over the chest above the shoulder). The body part (the torso) is not bounded.
 *
 * <p>A part's half width is measured across its bones: at points from 20 % to 80 % along each bone,
 * rays at right angles to it run until they meet a drawn line or the picture's edge (a colour step of
 * at least {@link PartMapper#INK_EDGE} to a neighbouring cell, or a transparent cell); the width there
 * is the length of the two rays together (a point on a line or outside the picture measures
 * nothing); a bone's half width is half the median of its widths (a wrinkle drawn inside the limb
 * narrows one section, not most), a part's the largest of its bones' (a hand's fingers are narrower
 * than the forearm that carries them). A part that measures narrower than the picture's silhouette around
 * its bones (a head, whose face lines stop every ray) reaches as far as the silhouette's half width
 * there instead (the largest over its bones of the shorter of two rays that stop only at the
 * silhouette); it still may not reach back past its joint by more than its drawn half width.
 *
 * <p>A limb drawn in front of the body (an arm, and the parts hanging off it) may show no line on its
 * body side: a sleeve of the shirt's colour in a flat drawing, whose rays on that side run on across
 * the chest. A section whose one ray is more than {@link #UNBOUNDED} times the other and crossed no
 * line on its way to the silhouette measures twice the shorter ray (a limb is about as wide on both
 * sides of its bone). Such a limb is <em>seamless</em> ({@link #seamless}) when at least half its
 * sections are, or when its drawn half width exceeds {@code UNBOUNDED} times the silhouette's (a
 * hand or another part's colour stopped the long rays): its half width is then the smaller of the
 * median of those sections and the silhouette's half width, and it reaches only
 * {@link #SEAMLESS_REACH} of it (plus a cell) from its bones. A part hanging off a seamless limb whose
 * sides show nothing within {@code UNBOUNDED} times that limb's half width (a forearm of the shirt's
 * colour laid across the shirt) takes the limb's half width and is seamless too. Every other part
 * keeps the measure above unchanged. All lengths are picture pixels; the reach is a bit mask per
 * grid cell. Immutable; built on the calling thread.
 */
final class LimbReach {
    /** A part reaches this many half widths from its bones (plus the margin). */
    static final double REACH = 1.5;
    /** The margin a part reaches beyond its width, as a fraction of the rig's diagonal. */
    static final double MARGIN_FRACTION = 0.02;
    /** Sections measured along each bone. */
    static final int SAMPLES = 7;
    /** A ray this many times longer than the other side's ran on into what the limb touches (see the class comment). */
    static final double UNBOUNDED = 3;
    /** A limb in front with no line along most of its sides reaches this many half widths (plus a cell) from its bones. */
    static final double SEAMLESS_REACH = 1.25;
    /** Rays give up after this fraction of the rig's diagonal. */
    static final double RAY_FRACTION = 0.25;

    private final int[] bits;
    private final double[] halfWidth;
    private final double[] silhouetteHalfWidth;
    private final boolean[] seamless;

    private LimbReach(int[] bits, double[] halfWidth, double[] silhouetteHalfWidth, boolean[] seamless) {
        this.bits = bits;
        this.halfWidth = halfWidth;
        this.silhouetteHalfWidth = silhouetteHalfWidth;
        this.seamless = seamless;
    }

    /** The reach of every part of {@code groups} over grid {@code g}; {@code band}: each part's blend band radius. */
    static LimbReach of(PartGrid g, PartGroups groups, double[] band) {
        SkeletonData rig = groups.rig();
        return of(g, groups, band, rig.restSegments(new double[4 * rig.boneCount()]));
    }

    /** The reach with the bones as the segments {@code seg} ({x0, y0, x1, y1} per bone, e.g. {@link LimbTips#trimmed}). */
    static LimbReach of(PartGrid g, PartGroups groups, double[] band, double[] seg) {
        SkeletonData rig = groups.rig();
        double[] box = rig.bounds();
        double diagonal = Math.hypot(box[2] - box[0], box[3] - box[1]);
        int n = groups.partCount();
        double[] half = new double[n], sil = new double[n];
        boolean[] open = new boolean[n];
        int[] bits = new int[g.opaque.length];
        double margin = MARGIN_FRACTION * diagonal;
        for (int p = 1; p < n && p < 32; p++) {
            double[] w = halfWidths(g, groups, p, RAY_FRACTION * diagonal, seg);
            half[p] = w[0];
            sil[p] = w[1];
            open[p] = inFront(groups, p) && w[1] > 0 && (w[2] >= 0.5 || w[0] > UNBOUNDED * w[1]);
            if (open[p]) {
                half[p] = Math.min(w[3], w[1]);
            }
            int q = groups.parentPart(p);
            if (q > 0 && open[q] && inFront(groups, p) && Math.min(w[0], w[1]) > UNBOUNDED * half[q]) {
                half[p] = half[q]; // a forearm of the shirt's colour laid over the shirt: as wide as the sleeve it comes from
                open[p] = true;
            }
        }
        for (int p = 1; p < n && p < 32; p++) {
            double reach = open[p] ? SEAMLESS_REACH * half[p] + g.factor : REACH * Math.max(half[p], sil[p]) + margin;
            int first = 4 * groups.firstBone(p);
            double fx = seg[first + 2] - seg[first], fy = seg[first + 3] - seg[first + 1], fl = Math.hypot(fx, fy);
            for (int b : groups.bones(p)) {
                mark(g, bits, 1 << p, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3], reach,
                        seg[first], seg[first + 1], fl > 0 ? fx / fl : 0, fl > 0 ? fy / fl : 0, Math.min(half[p], band[p]));
            }
        }
        return new LimbReach(bits, half, sil, open);
    }

    /** True when part {@code p} may take grid cell {@code cell} (always for the body part and parts past the 31st). */
    boolean allows(int p, int cell) {
        return p <= 0 || p >= 32 || (bits[cell] & (1 << p)) != 0;
    }

    /** True when part {@code p} is a limb in front whose sides show no line along most of its bones (the seamless rule of the class comment). */
    boolean seamless(int p) {
        return p > 0 && p < seamless.length && seamless[p];
    }

    /** Part {@code p}'s measured (drawn) half width in picture pixels (0 for the body part). */
    double halfWidth(int p) {
        return halfWidth[p];
    }

    /**
     * The smaller of part {@code p}'s drawn half width and the silhouette's half width at its bones,
     * in picture pixels: a leg in trousers or a skirt with no line between the legs measures both legs
     * across as drawn, but its outer side shows the silhouette.
     */
    double narrowHalfWidth(int p) {
        return Math.min(halfWidth[p], silhouetteHalfWidth[p]);
    }

    /**
     * Marks the cells within {@code reach} of segment a-b and not more than {@code back} behind the
     * line through the joint (jx, jy) at right angles to the part's first bone (direction ux, uy).
     */
    private static void mark(PartGrid g, int[] bits, int bit, double ax, double ay, double bx, double by, double reach,
                             double jx, double jy, double ux, double uy, double back) {
        int f = g.factor;
        int x0 = Math.max(0, (int) Math.floor((Math.min(ax, bx) - reach) / f));
        int y0 = Math.max(0, (int) Math.floor((Math.min(ay, by) - reach) / f));
        int x1 = Math.min(g.width - 1, (int) Math.floor((Math.max(ax, bx) + reach) / f));
        int y1 = Math.min(g.height - 1, (int) Math.floor((Math.max(ay, by) + reach) / f));
        double r2 = reach * reach;
        for (int cy = y0; cy <= y1; cy++) {
            double py = (cy + 0.5) * f;
            for (int cx = x0; cx <= x1; cx++) {
                double px = (cx + 0.5) * f;
                if ((px - jx) * ux + (py - jy) * uy >= -back && Geometry.pointSegmentDistanceSq(px, py, ax, ay, bx, by) <= r2) {
                    bits[g.index(cx, cy)] |= bit;
                }
            }
        }
    }

    /**
     * Part p's drawn half width and the silhouette's half width by the rule in the class comment, in
     * picture pixels, the share of its sections whose one side runs on unbounded, and its half width
     * with those sections taken as twice their shorter ray.
     */
    static double[] halfWidths(PartGrid g, PartGroups groups, int p, double cap, double[] seg) {
        double half = 0, silhouette = 0;
        int measured = 0, mirrored = 0;
        double[] widths = new double[SAMPLES], mirrors = new double[SAMPLES];
        double seamlessHalf = 0;
        for (int b : groups.bones(p)) {
            double sx = seg[4 * b], sy = seg[4 * b + 1];
            double dx = seg[4 * b + 2] - sx, dy = seg[4 * b + 3] - sy, len = Math.hypot(dx, dy);
            double nx = len > 0 ? -dy / len : 1, ny = len > 0 ? dx / len : 0;
            int k = 0;
            for (int s = 0; s < SAMPLES; s++) {
                double t = 0.2 + 0.6 * s / (SAMPLES - 1), x = sx + t * dx, y = sy + t * dy;
                int cx = (int) Math.floor(x / g.factor), cy = (int) Math.floor(y / g.factor);
                if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height || !g.opaque[g.index(cx, cy)] || onLine(g, g.index(cx, cy))) {
                    continue; // a bone on the outline measures nothing there
                }
                double one = ray(g, x, y, nx, ny, cap, false), other = ray(g, x, y, -nx, -ny, cap, false);
                double oneSil = ray(g, x, y, nx, ny, cap, true), otherSil = ray(g, x, y, -nx, -ny, cap, true);
                double near = Math.min(one, other), far = Math.max(one, other), farSil = one > other ? oneSil : otherSil;
                boolean open = far > UNBOUNDED * near && far >= farSil - 2 * g.factor; // ran on to the silhouette, crossing no line
                mirrors[k] = open ? 2 * near : one + other;
                widths[k++] = one + other;
                measured++;
                mirrored += open ? 1 : 0;
                silhouette = Math.max(silhouette, Math.min(oneSil, otherSil));
            }
            if (k > 0) {
                java.util.Arrays.sort(widths, 0, k);
                java.util.Arrays.sort(mirrors, 0, k);
                half = Math.max(half, widths[k / 2] / 2);
                seamlessHalf = Math.max(seamlessHalf, mirrors[k / 2] / 2);
            }
        }
        return new double[]{half, silhouette, measured == 0 ? 0 : (double) mirrored / measured, seamlessHalf};
    }

    /** True when part p is a limb drawn in front of the body part, or hangs off one (an arm and its forearm). */
    private static boolean inFront(PartGroups groups, int p) {
        int q = p;
        while (q > 0 && groups.parentPart(q) > 0) {
            q = groups.parentPart(q);
        }
        return q > 0 && groups.parentPart(q) == 0 && groups.drawRank(q) > groups.drawRank(0);
    }

    /**
     * How far from (x, y) along unit direction (ux, uy) the first stop lies, in picture pixels, at
     * most {@code cap}: a transparent cell, or (unless {@code silhouetteOnly}) a cell on a drawn line.
     * Stops within the first two pixels are passed (a bone drawn along a line).
     */
    private static double ray(PartGrid g, double x, double y, double ux, double uy, double cap, boolean silhouetteOnly) {
        int f = g.factor;
        double step = 0.5 * f;
        for (double s = 0; s < cap; s += step) {
            int cx = (int) Math.floor((x + s * ux) / f), cy = (int) Math.floor((y + s * uy) / f);
            if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height) {
                return s;
            }
            int i = g.index(cx, cy);
            if (!g.opaque[i]) {
                return s;
            }
            if (!silhouetteOnly && s >= 2 && onLine(g, i)) {
                return s;
            }
        }
        return cap;
    }

    /** True for an opaque cell with a colour step of at least {@link PartMapper#INK_EDGE} to a 4-neighbour, or next to a transparent one. */
    static boolean onLine(PartGrid g, int i) {
        int c = g.colour[i], s = g.stride;
        for (int j : new int[]{i - 1, i + 1, i - s, i + s}) {
            if (!g.opaque[j] || PartMapper.colourStep(c, g.colour[j]) >= PartMapper.INK_EDGE) {
                return true;
            }
        }
        return false;
    }
}
