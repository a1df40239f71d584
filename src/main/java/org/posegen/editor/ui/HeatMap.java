package org.posegen.editor.ui;

import org.posegen.editor.EditorSession;

/**
 * The weight map as vertex colours (r g b a per vertex) for the view's heat map: with a bone
 * selected, its weight on a blue (0) to red (1) ramp; otherwise each vertex in the colour of the
 * bone that moves it most. Recomputed only when marked stale (weights or selection changed), not
 * per frame; allocates only when the mesh changes size.
 */
final class HeatMap {
    private float[] heat = new float[0];
    private boolean stale = true;

    /** Marks the colours out of date. */
    void stale() {
        stale = true;
    }

    /**
     * Recomputes the heat map: with a bone selected, its weight at every vertex on a blue (0) to
     * red (1) ramp; otherwise each vertex in the colour of the bone that moves it most. Runs when
     * weights or the selection change, not per frame.
     */
    float[] update(EditorSession model) {
        if (!stale) {
            return heat;
        }
        org.posegen.scene.RiggedCharacter ch = model.character();
        int n = model.mesh().vertexCount();
        if (heat.length != 4 * n) {
            heat = new float[4 * n];
        }
        stale = false;
        if (ch == null) {
            java.util.Arrays.fill(heat, 0f);
            return heat;
        }
        write(ch.weights(), model.selectedBone(), heat);
        return heat;
    }

    /**
     * Writes the heat map of {@code w} into {@code heat} (r g b a per vertex, {@code 4 *
     * vertexCount} floats): with bone {@code b} (not -1) its weight on the ramp, else each vertex in
     * the colour of the bone that moves it most. Used for the whole canvas and for each body part.
     */
    static void write(org.posegen.skinning.Weights w, int b, float[] heat) {
        int n = w.vertexCount();
        int nb = w.boneCount();
        for (int v = 0; v < n; v++) {
            int o = 4 * v;
            if (b >= 0) {
                float x = w.get(v, b);
                ramp(x, heat, o);
                heat[o + 3] = 0.25f + 0.5f * x;
            } else {
                int d = w.dominantBone(v);
                java.awt.Color c = java.awt.Color.getHSBColor((d * 0.61803f) % 1f, 0.75f, 0.95f);
                heat[o] = c.getRed() / 255f;
                heat[o + 1] = c.getGreen() / 255f;
                heat[o + 2] = c.getBlue() / 255f;
                heat[o + 3] = 0.2f + 0.45f * w.get(v, d) * (nb > 1 ? 1f : 0f);
            }
        }
    }

    private static final float[][] RAMP_STOPS = {{0.23f, 0.30f, 0.75f}, {0.30f, 0.75f, 0.65f}, {0.96f, 0.78f, 0.20f}, {0.85f, 0.16f, 0.10f}};

    /** Blue, teal, yellow, red for 0, 1/3, 2/3, 1 (runs per vertex inside display: allocates nothing). */
    private static void ramp(float x, float[] out, int o) {
        float[][] stops = RAMP_STOPS;
        float t = Math.max(0f, Math.min(1f, x)) * 3f;
        int i = Math.min(2, (int) t);
        float f = t - i;
        for (int k = 0; k < 3; k++) {
            out[o + k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
        }
    }
}
