package org.posegen.picking;

import org.posegen.skeleton.BoneKite;

/**
 * The pickable shapes, as the renderer draws them: a bone is its {@link BoneKite}, a control point
 * a square around its position. Each is two triangles over four corners, corners (0, 1, 2) and
 * (0, 2, 3). Static and allocation free.
 */
public final class BoneShape {
    private BoneShape() {
    }

    /** The four corners of the square of side {@code side} centred on (x, y), clockwise from top-left. */
    public static void square(float x, float y, float side, float[] out) {
        float h = side / 2;
        out[0] = x - h;
        out[1] = y - h;
        out[2] = x + h;
        out[3] = y - h;
        out[4] = x + h;
        out[5] = y + h;
        out[6] = x - h;
        out[7] = y + h;
    }
}
