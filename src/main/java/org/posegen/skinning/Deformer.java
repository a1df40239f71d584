package org.posegen.skinning;

import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.Skeleton;

/**
 * Linear blend skinning (Lander 1998): a vertex moves by the weighted blend of what each of its
 * bones' rest-to-pose motions does to it. Computed as rest + sum of w * (T(rest) - rest), so the
 * rest pose reproduces the rest positions exactly. Holds its scratch arrays, so a drag loop does
 * not allocate; one deformer per thread.
 */
public final class Deformer {
    private final double[] transforms;

    public Deformer(int boneCount) {
        this.transforms = new double[6 * boneCount];
    }

    /** Writes the deformed positions of {@code mesh} for the current pose of {@code skeleton}. */
    public void deform(CanvasMesh mesh, Influences influences, Skeleton skeleton) {
        if (influences.vertexCount() != mesh.vertexCount()) {
            throw new IllegalArgumentException("influences cover " + influences.vertexCount()
                    + " vertices, the mesh has " + mesh.vertexCount());
        }
        skeleton.writeTransforms(transforms);
        deform(mesh.restPositions(), mesh.positions(), influences, transforms);
    }

    /**
     * Deforms {@code rest} into {@code out} (x y per vertex) with six doubles per bone
     * ({@code m00 m01 tx m10 m11 ty}).
     */
    public static void deform(float[] rest, float[] out, Influences inf, double[] t) {
        int[] offsets = inf.offsets;
        int[] bones = inf.bones;
        float[] weights = inf.weights;
        int n = offsets.length - 1;
        for (int v = 0; v < n; v++) {
            double x = rest[2 * v], y = rest[2 * v + 1];
            double dx = 0, dy = 0;
            for (int k = offsets[v], end = offsets[v + 1]; k < end; k++) {
                int o = 6 * bones[k];
                double w = weights[k];
                dx += w * ((t[o] - 1) * x + t[o + 1] * y + t[o + 2]);
                dy += w * (t[o + 3] * x + (t[o + 4] - 1) * y + t[o + 5]);
            }
            out[2 * v] = (float) (x + dx);
            out[2 * v + 1] = (float) (y + dy);
        }
    }
}
