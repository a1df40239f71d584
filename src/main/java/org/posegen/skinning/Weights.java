package org.posegen.skinning;

/**
 * The weight map: the weight of vertex {@code v} for bone {@code b} is {@code values()[v * boneCount + b]};
 * every vertex's weights are in [0, 1] and sum to 1.
 */
public final class Weights {
    private final int vertexCount;
    private final int boneCount;
    private final float[] values;

    public Weights(int vertexCount, int boneCount) {
        this(vertexCount, boneCount, new float[vertexCount * boneCount]);
    }

    public Weights(int vertexCount, int boneCount, float[] values) {
        if (values.length != vertexCount * boneCount) {
            throw new IllegalArgumentException("weights has " + values.length + " values, needs "
                    + vertexCount + " x " + boneCount);
        }
        this.vertexCount = vertexCount;
        this.boneCount = boneCount;
        this.values = values;
    }

    public int vertexCount() {
        return vertexCount;
    }

    public int boneCount() {
        return boneCount;
    }

    /** The backing array, in the layout the class comment gives; writers must keep it normalised. */
    public float[] values() {
        return values;
    }

    public float get(int vertex, int bone) {
        return values[vertex * boneCount + bone];
    }

    /** A deep copy. */
    public Weights copy() {
        return new Weights(vertexCount, boneCount, values.clone());
    }

    /**
     * Rescales vertex {@code v}'s weights to sum to 1; a vertex whose weights are all 0 goes to
     * bone {@code fallbackBone}.
     */
    public void normalizeVertex(int v, int fallbackBone) {
        int o = v * boneCount;
        double sum = 0;
        for (int b = 0; b < boneCount; b++) {
            float w = values[o + b];
            if (!(w > 0)) {
                values[o + b] = 0;
                w = 0;
            }
            sum += w;
        }
        if (sum <= 0) {
            values[o + fallbackBone] = 1;
            return;
        }
        float inv = (float) (1.0 / sum);
        for (int b = 0; b < boneCount; b++) {
            values[o + b] *= inv;
        }
    }

    /** The bone with the largest weight at vertex {@code v} (the first of equals). */
    public int dominantBone(int v) {
        int o = v * boneCount;
        int best = 0;
        for (int b = 1; b < boneCount; b++) {
            if (values[o + b] > values[o + best]) {
                best = b;
            }
        }
        return best;
    }
}
