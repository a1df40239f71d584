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
 * All lengths are picture pixels; the reach is a bit mask per grid cell. Immutable; built on the
 * calling thread.
 */
final class LimbReach {
    /** A part reaches this many half widths from its bones (plus the margin). */
    static final double REACH = 1.5;
    /** The margin a part reaches beyond its width, as a fraction of the rig's diagonal. */
    static final double MARGIN_FRACTION = 0.02;
    /** Sections measured along each bone. */
    static final int SAMPLES = 7;
    /** Rays give up after this fraction of the rig's diagonal. */
    static final double RAY_FRACTION = 0.25;

    private final int[] bits;
    private final double[] halfWidth;
    private final double[] silhouetteHalfWidth;

    private LimbReach(int[] bits, double[] halfWidth, double[] silhouetteHalfWidth) {
        this.bits = bits;
        this.halfWidth = halfWidth;
        this.silhouetteHalfWidth = silhouetteHalfWidth;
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
        int[] bits = new int[g.opaque.length];
        double margin = MARGIN_FRACTION * diagonal;
        for (int p = 1; p < n && p < 32; p++) {
            double[] w = halfWidths(g, groups, p, RAY_FRACTION * diagonal, seg);
            half[p] = w[0];
            sil[p] = w[1];
            double reach = REACH * Math.max(w[0], w[1]) + margin;
            int first = 4 * groups.firstBone(p);
            double fx = seg[first + 2] - seg[first], fy = seg[first + 3] - seg[first + 1], fl = Math.hypot(fx, fy);
            for (int b : groups.bones(p)) {
                mark(g, bits, 1 << p, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3], reach,
                        seg[first], seg[first + 1], fl > 0 ? fx / fl : 0, fl > 0 ? fy / fl : 0, Math.min(half[p], band[p]));
            }
        }
        return new LimbReach(bits, half, sil);
    }

    /** True when part {@code p} may take grid cell {@code cell} (always for the body part and parts past the 31st). */
    boolean allows(int p, int cell) {
        return p <= 0 || p >= 32 || (bits[cell] & (1 << p)) != 0;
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

    /** Part p's drawn half width and the silhouette's half width by the rule in the class comment, in picture pixels. */
    static double[] halfWidths(PartGrid g, PartGroups groups, int p, double cap, double[] seg) {
        double half = 0, silhouette = 0;
        double[] widths = new double[SAMPLES];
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
                widths[k++] = ray(g, x, y, nx, ny, cap, false) + ray(g, x, y, -nx, -ny, cap, false);
                silhouette = Math.max(silhouette, Math.min(ray(g, x, y, nx, ny, cap, true), ray(g, x, y, -nx, -ny, cap, true)));
            }
            if (k > 0) {
                java.util.Arrays.sort(widths, 0, k);
                half = Math.max(half, widths[k / 2] / 2);
            }
        }
        return new double[]{half, silhouette};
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
