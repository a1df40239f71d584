package org.posegen.math;

/**
 * Plane geometry on primitives, in picture pixels (origin top-left, x right, y down).
 * Stateless and allocation free.
 */
public final class Geometry {
    private Geometry() {
    }

    /** Which part of a segment a point is nearest to (thesis 5.4.4). */
    public enum SegmentPart { START, INTERIOR, END }

    /**
     * Tells which of the thesis's three cases holds for point p and segment a-b: the point lies
     * beyond the start (the angle at a is obtuse), beyond the end (the angle at b is obtuse), or
     * between them, where the perpendicular distance to the line applies.
     */
    public static SegmentPart nearestPart(double px, double py, double ax, double ay, double bx, double by) {
        double abx = bx - ax, aby = by - ay;
        double dotA = (px - ax) * abx + (py - ay) * aby;
        if (dotA <= 0) {
            return SegmentPart.START;
        }
        double dotB = (px - bx) * -abx + (py - by) * -aby;
        if (dotB <= 0) {
            return SegmentPart.END;
        }
        return SegmentPart.INTERIOR;
    }

    /** Squared distance from point p to segment a-b; a zero-length segment counts as the point a. */
    public static double pointSegmentDistanceSq(double px, double py, double ax, double ay, double bx, double by) {
        double abx = bx - ax, aby = by - ay;
        double apx = px - ax, apy = py - ay;
        double dotA = apx * abx + apy * aby;
        if (dotA <= 0) {
            return apx * apx + apy * apy;
        }
        double len2 = abx * abx + aby * aby;
        if (dotA >= len2) {
            double bpx = px - bx, bpy = py - by;
            return bpx * bpx + bpy * bpy;
        }
        // Interior: perpendicular distance, from the cross product with the direction.
        double cross = apx * aby - apy * abx;
        return cross * cross / len2;
    }

    /** Distance from point p to segment a-b in pixels. */
    public static double pointSegmentDistance(double px, double py, double ax, double ay, double bx, double by) {
        return Math.sqrt(pointSegmentDistanceSq(px, py, ax, ay, bx, by));
    }

    /** Squared distance between two points. */
    public static double dst2(double x1, double y1, double x2, double y2) {
        double dx = x2 - x1, dy = y2 - y1;
        return dx * dx + dy * dy;
    }
}
