package org.posegen.skinning;

/**
 * A compact form of a weight map for deformation: for vertex {@code v}, entries
 * {@code offsets[v] .. offsets[v+1]-1} of {@code bones} and {@code weights} list the bones that
 * move it and their weights (summing to 1). Weights below {@link #PRUNE} are left out and the rest
 * rescaled, which changes a deformed position by a negligible amount.
 */
public final class Influences {
    /** Weights below this are not worth a multiply per frame. */
    public static final float PRUNE = 1e-5f;

    final int[] offsets;
    final int[] bones;
    final float[] weights;

    private Influences(int[] offsets, int[] bones, float[] weights) {
        this.offsets = offsets;
        this.bones = bones;
        this.weights = weights;
    }

    /** Builds the compact form of {@code w}. */
    public static Influences of(Weights w) {
        int n = w.vertexCount();
        int nb = w.boneCount();
        float[] v = w.values();
        int[] offsets = new int[n + 1];
        int count = 0;
        for (int i = 0; i < n; i++) {
            offsets[i] = count;
            int o = i * nb;
            int kept = 0;
            for (int b = 0; b < nb; b++) {
                if (v[o + b] >= PRUNE) {
                    kept++;
                }
            }
            count += kept == 0 ? 1 : kept;
        }
        offsets[n] = count;
        int[] bones = new int[count];
        float[] weights = new float[count];
        for (int i = 0; i < n; i++) {
            int o = i * nb;
            int k = offsets[i];
            double sum = 0;
            for (int b = 0; b < nb; b++) {
                if (v[o + b] >= PRUNE) {
                    bones[k] = b;
                    weights[k] = v[o + b];
                    sum += v[o + b];
                    k++;
                }
            }
            if (k == offsets[i]) { // cannot happen for normalised weights; be safe
                bones[k] = w.dominantBone(i);
                weights[k] = 1;
                continue;
            }
            for (int j = offsets[i]; j < k; j++) {
                weights[j] = (float) (weights[j] / sum);
            }
        }
        return new Influences(offsets, bones, weights);
    }

    public int vertexCount() {
        return offsets.length - 1;
    }

    /** Total number of (vertex, bone) pairs kept. */
    public int size() {
        return bones.length;
    }
}
