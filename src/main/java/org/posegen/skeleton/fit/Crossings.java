package org.posegen.skeleton.fit;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;

/**
 * Finds bones that cross each other (bones sharing a joint may touch there). An arm may cross the
 * spine: a forearm or hand laid over the body does in the picture.
 */
final class Crossings {
    private Crossings() {
    }

    /** "a and b" for the first pair of crossing bones, or null. */
    static String find(SkeletonData rig) {
        int n = rig.boneCount();
        for (int i = 0; i < n; i++) {
            for (int k = i + 1; k < n; k++) {
                BoneData a = rig.bone(i), b = rig.bone(k);
                if (sharesEnd(a, b) || overBody(a, b) || overBody(b, a)) {
                    continue;
                }
                if (cross(a.startX(), a.startY(), a.endX(), a.endY(), b.startX(), b.startY(), b.endX(), b.endY())) {
                    return "'" + a.name() + "' and '" + b.name() + "'";
                }
            }
        }
        return null;
    }

    private static boolean overBody(BoneData arm, BoneData body) {
        String n = arm.name();
        return body.name().equals("spine") && (n.startsWith("upper_arm_") || n.startsWith("lower_arm_") || n.startsWith("hand_"));
    }

    private static boolean sharesEnd(BoneData a, BoneData b) {
        double[][] pa = {{a.startX(), a.startY()}, {a.endX(), a.endY()}};
        double[][] pb = {{b.startX(), b.startY()}, {b.endX(), b.endY()}};
        for (double[] p : pa) {
            for (double[] q : pb) {
                if (Math.abs(p[0] - q[0]) < 1e-9 && Math.abs(p[1] - q[1]) < 1e-9) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Proper intersection of two segments (merely touching does not count). */
    static boolean cross(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
        double d1 = orient(cx, cy, dx, dy, ax, ay), d2 = orient(cx, cy, dx, dy, bx, by);
        double d3 = orient(ax, ay, bx, by, cx, cy), d4 = orient(ax, ay, bx, by, dx, dy);
        return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
    }

    private static double orient(double ax, double ay, double bx, double by, double px, double py) {
        return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    }
}
