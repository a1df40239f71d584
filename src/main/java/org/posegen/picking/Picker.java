package org.posegen.picking;

import org.posegen.skeleton.BoneKite;

/**
 * Finds what a pick ray hits: control points first (they have priority over bones), then bones.
 * Every bone is its kite ({@link BoneKite#kite}) and every control point its square, each two
 * triangles tested with {@link RayTriangle}. Objects lie in layers just above the picture plane in
 * the order they are drawn (bones in index order with the selected one last, on top; control
 * points in index order above all bones), so the nearest hit, the smallest ray parameter, is the
 * object drawn on top. Sizes are given in screen pixels and converted with the view's
 * picture-pixels-per-screen-pixel. Not thread-safe (it keeps scratch arrays); allocation free.
 */
public final class Picker {
    /** What a pick found. */
    public enum Kind { NONE, CONTROL_POINT, BONE }

    /** Distance in z between two drawing layers. */
    static final double LAYER = 1e-3;

    /** The result of a pick; a mutable value the caller keeps and passes in. */
    public static final class Hit {
        /** What was hit. */
        public Kind kind = Kind.NONE;
        /** Index of the control point or bone hit, -1 for none. */
        public int index = -1;
        /** Ray parameter of the hit. */
        public double t = Double.NaN;
        /** Hit point in picture pixels. */
        public double x = Double.NaN, y = Double.NaN;

        public Hit clear() {
            kind = Kind.NONE;
            index = -1;
            t = x = y = Double.NaN;
            return this;
        }

        public boolean isNone() {
            return kind == Kind.NONE;
        }

        @Override
        public String toString() {
            return kind == Kind.NONE ? "Hit[none]" : "Hit[" + kind + " " + index + " at (" + x + ", " + y + "), t " + t + "]";
        }
    }

    private final float boneMinHalfWidthPx;
    private final float controlPointSizePx;
    private final float[] corners = new float[8];
    private final double[] tuv = new double[3];

    /**
     * @param boneMinHalfWidthPx least half width of a bone's pick shape, in screen pixels
     * @param controlPointSizePx side of a control point's pick square, in screen pixels
     */
    public Picker(float boneMinHalfWidthPx, float controlPointSizePx) {
        if (!(boneMinHalfWidthPx >= 0) || !(controlPointSizePx > 0)) {
            throw new IllegalArgumentException("pick sizes must be positive, got " + boneMinHalfWidthPx + " and " + controlPointSizePx);
        }
        this.boneMinHalfWidthPx = boneMinHalfWidthPx;
        this.controlPointSizePx = controlPointSizePx;
    }

    /**
     * Picks with a ray.
     *
     * @param unitsPerPixel picture pixels per screen pixel ({@link Camera#unitsPerPixel()})
     * @param controlPoints x y per control point in picture pixels, or null for none
     * @param segments      x0 y0 x1 y1 per bone in picture pixels, or null for none
     * @param selectedBone  the bone drawn on top, or -1
     * @param out           receives the result
     * @return {@code out}
     */
    public Hit pick(Ray ray, double unitsPerPixel, float[] controlPoints, float[] segments, int selectedBone, Hit out) {
        out.clear();
        int bones = segments == null ? 0 : segments.length / 4;
        if (controlPoints != null) {
            float side = (float) (controlPointSizePx * unitsPerPixel);
            for (int p = 0, n = controlPoints.length / 2; p < n; p++) {
                BoneShape.square(controlPoints[2 * p], controlPoints[2 * p + 1], side, corners);
                test(ray, (bones + 1 + p) * LAYER, Kind.CONTROL_POINT, p, out);
            }
            if (!out.isNone()) {
                return out; // control points have priority over bones
            }
        }
        float minHalf = (float) (boneMinHalfWidthPx * unitsPerPixel);
        int sel = selectedBone >= 0 && selectedBone < bones ? selectedBone : -1;
        int slot = 0;
        for (int i = 0; i <= bones; i++) {
            int b = i < bones ? i : sel;
            if (b < 0 || (i < bones && b == sel)) {
                continue;
            }
            int s = 4 * b;
            if (BoneKite.kite(segments[s], segments[s + 1], segments[s + 2], segments[s + 3], minHalf, corners)) {
                test(ray, (slot + 1) * LAYER, Kind.BONE, b, out);
            }
            slot++;
        }
        return out;
    }

    /** Tests the two triangles of the quad in {@link #corners} at height z; keeps the nearer hit. */
    private void test(Ray ray, double z, Kind kind, int index, Hit out) {
        float[] c = corners;
        double t = RayTriangle.intersect(ray, c[0], c[1], z, c[2], c[3], z, c[4], c[5], z, tuv);
        if (Double.isNaN(t)) {
            t = RayTriangle.intersect(ray, c[0], c[1], z, c[4], c[5], z, c[6], c[7], z, tuv);
        }
        if (Double.isNaN(t) || (!out.isNone() && t >= out.t)) {
            return;
        }
        out.kind = kind;
        out.index = index;
        out.t = t;
        out.x = ray.x(t);
        out.y = ray.y(t);
    }
}
