package org.posegen.skinning;

import java.util.Arrays;

import org.posegen.math.Geometry;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.SkeletonData;

/**
 * A round brush that paints one bone's weights on a weight map and keeps every vertex normalised.
 * A dab at (x, y) with radius R and strength s changes each vertex within R by the amount
 * {@code a = s * (1 - (d/R)^2)^2} (d its distance to the centre: full at the centre, fading
 * smoothly to 0 at the rim):
 * <ul>
 *   <li>{@link Mode#ADD}: the bone's weight w moves towards 1, {@code w + a (1 - w)};</li>
 *   <li>{@link Mode#SUBTRACT}: it moves towards 0, {@code w (1 - a)};</li>
 *   <li>{@link Mode#SMOOTH}: it moves towards the mean of its mesh neighbours' weights for the
 *       bone, {@code w + a (mean - w)}.</li>
 * </ul>
 * The other bones of the vertex then share the rest, {@code 1 - w'}, in proportion to what they
 * had. A vertex that had nothing but this bone gives what it loses to the other bones in proportion
 * to its mesh neighbours' weights for them, or, when its neighbours also belong to this bone alone,
 * to the bone nearest to it after this one (straight distance at rest). All values are read before
 * any is written, so a dab does not depend on vertex order.
 *
 * <p>Each dab returns a {@link WeightEdit} holding the changed rows before and after; fold a drag's
 * dabs with {@link WeightEdit#then} into one undo step. After a dab (or an undo) refresh what is
 * derived from the weights, e.g. {@code RiggedCharacter.setWeights(weights)}. Not thread-safe.
 */
public final class WeightBrush {
    /** What a dab does to the selected bone's weight. */
    public enum Mode { ADD, SUBTRACT, SMOOTH }

    private final int vertexCount;
    private final int boneCount;
    private final float[] rest;
    private final double[] segments;
    private final int[] neighbourOffsets;
    private final int[] neighbours;
    private final double[] row;
    private final double[] share;

    /** A brush for weight maps over {@code mesh}'s vertices and {@code rig}'s bones. */
    public WeightBrush(CanvasMesh mesh, SkeletonData rig) {
        this.vertexCount = mesh.vertexCount();
        this.boneCount = rig.boneCount();
        this.rest = mesh.restPositions();
        this.segments = SkinningService.segments(rig);
        int[][] csr = adjacency(mesh.triangles(), vertexCount);
        this.neighbourOffsets = csr[0];
        this.neighbours = csr[1];
        this.row = new double[boneCount];
        this.share = new double[boneCount];
    }

    /**
     * Applies one dab to {@code weights} (changed in place) and returns what changed.
     *
     * @param positions where the brush sees the vertices, x y per vertex in picture pixels: the
     *                  mesh's rest positions, or its deformed positions when painting on the posed
     *                  character
     * @param bone      the selected bone's index
     * @param x         brush centre, picture pixels
     * @param y         brush centre, picture pixels
     * @param radius    brush radius in picture pixels, positive
     * @param strength  0 (no effect) to 1 (full effect at the centre)
     * @return the rows of the vertices whose weights changed, before and after; empty if none did
     */
    public WeightEdit dab(Weights weights, float[] positions, int bone, Mode mode, double x, double y,
                          double radius, double strength) {
        if (weights.vertexCount() != vertexCount || weights.boneCount() != boneCount) {
            throw new IllegalArgumentException("weights are " + weights.vertexCount() + "x" + weights.boneCount()
                    + ", the brush needs " + vertexCount + "x" + boneCount);
        }
        if (positions.length != 2 * vertexCount) {
            throw new IllegalArgumentException("positions have " + positions.length + " floats, needs " + 2 * vertexCount);
        }
        if (bone < 0 || bone >= boneCount) {
            throw new IllegalArgumentException("bone " + bone + " is not one of the " + boneCount + " bones");
        }
        if (!(radius > 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("brush radius must be a positive number of pixels, got " + radius);
        }
        if (!(strength >= 0 && strength <= 1)) {
            throw new IllegalArgumentException("brush strength must be in [0, 1], got " + strength);
        }
        if (mode == null) {
            throw new IllegalArgumentException("brush mode must not be null");
        }
        int nb = boneCount;
        if (strength == 0) {
            return WeightEdit.empty(nb);
        }
        float[] w = weights.values();
        double r2 = radius * radius;
        int[] hit = new int[16];
        int hits = 0;
        float[] after = new float[16 * nb];
        for (int v = 0; v < vertexCount; v++) {
            double d2 = Geometry.dst2(x, y, positions[2 * v], positions[2 * v + 1]);
            if (d2 >= r2) {
                continue;
            }
            double fall = 1 - d2 / r2;
            double amount = strength * fall * fall;
            if (!paint(w, v, bone, mode, amount)) {
                continue;
            }
            if (hits == hit.length) {
                hit = Arrays.copyOf(hit, 2 * hits);
                after = Arrays.copyOf(after, 2 * hits * nb);
            }
            for (int b = 0; b < nb; b++) {
                after[hits * nb + b] = (float) row[b];
            }
            hit[hits++] = v;
        }
        // keep only rows that really differ, then write them all at once
        int[] changed = new int[hits];
        float[] before = new float[hits * nb];
        float[] kept = new float[hits * nb];
        int k = 0;
        for (int i = 0; i < hits; i++) {
            int o = hit[i] * nb;
            boolean differs = false;
            for (int b = 0; b < nb; b++) {
                if (after[i * nb + b] != w[o + b]) {
                    differs = true;
                    break;
                }
            }
            if (differs) {
                System.arraycopy(w, o, before, k * nb, nb);
                System.arraycopy(after, i * nb, kept, k * nb, nb);
                changed[k++] = hit[i];
            }
        }
        WeightEdit edit = new WeightEdit(nb, Arrays.copyOf(changed, k), Arrays.copyOf(before, k * nb),
                Arrays.copyOf(kept, k * nb));
        edit.redo(weights);
        return edit;
    }

    /**
     * Computes vertex {@code v}'s new row into {@link #row} from the unchanged weights; false when
     * the dab cannot change it.
     */
    private boolean paint(float[] w, int v, int bone, Mode mode, double amount) {
        int nb = boneCount;
        int o = v * nb;
        double old = w[o + bone];
        double target = switch (mode) {
            case ADD -> old + amount * (1 - old);
            case SUBTRACT -> old * (1 - amount);
            case SMOOTH -> old + amount * (neighbourMean(w, v, bone) - old);
        };
        target = Math.max(0, Math.min(1, target));
        double others = 0;
        for (int b = 0; b < nb; b++) {
            row[b] = w[o + b];
            if (b != bone) {
                others += row[b];
            }
        }
        if (others > 0) {
            double scale = (1 - target) / others;
            for (int b = 0; b < nb; b++) {
                row[b] = b == bone ? target : row[b] * scale;
            }
        } else {
            if (target >= 1 || nb == 1) {
                return false; // all on this bone and staying so
            }
            recipients(w, v, bone);
            for (int b = 0; b < nb; b++) {
                row[b] = b == bone ? target : (1 - target) * share[b];
            }
        }
        double sum = 0;
        for (int b = 0; b < nb; b++) {
            sum += row[b];
        }
        for (int b = 0; b < nb; b++) {
            row[b] /= sum; // sums to 1 up to rounding already; this removes the rounding
        }
        return true;
    }

    /** Mean of bone {@code bone}'s weight over the mesh neighbours of {@code v} (its own if it has none). */
    private double neighbourMean(float[] w, int v, int bone) {
        int from = neighbourOffsets[v], to = neighbourOffsets[v + 1];
        if (from == to) {
            return w[v * boneCount + bone];
        }
        double sum = 0;
        for (int k = from; k < to; k++) {
            sum += w[neighbours[k] * boneCount + bone];
        }
        return sum / (to - from);
    }

    /**
     * Fills {@link #share} with how a vertex that belongs to {@code bone} alone hands weight to the
     * other bones: their share among its neighbours, else all to the next-nearest bone.
     */
    private void recipients(float[] w, int v, int bone) {
        int nb = boneCount;
        Arrays.fill(share, 0);
        double total = 0;
        for (int k = neighbourOffsets[v]; k < neighbourOffsets[v + 1]; k++) {
            int o = neighbours[k] * nb;
            for (int b = 0; b < nb; b++) {
                if (b != bone) {
                    share[b] += w[o + b];
                    total += w[o + b];
                }
            }
        }
        if (total > 0) {
            for (int b = 0; b < nb; b++) {
                share[b] /= total;
            }
            return;
        }
        int best = SkinningService.nearestBone(rest[2 * v], rest[2 * v + 1], segments, bone);
        share[best] = 1;
    }

    /** Vertex neighbours along triangle edges, compressed rows: {offsets (n + 1), neighbours}. */
    static int[][] adjacency(int[] triangles, int n) {
        int[] degree = new int[n + 1];
        for (int t = 0; t < triangles.length; t += 3) {
            for (int e = 0; e < 3; e++) {
                degree[triangles[t + e]] += 2;
            }
        }
        int[] start = new int[n + 1];
        for (int v = 0; v < n; v++) {
            start[v + 1] = start[v] + degree[v];
        }
        int[] raw = new int[start[n]];
        int[] fill = Arrays.copyOf(start, n);
        for (int t = 0; t < triangles.length; t += 3) {
            for (int e = 0; e < 3; e++) {
                int a = triangles[t + e], b = triangles[t + (e + 1) % 3];
                raw[fill[a]++] = b;
                raw[fill[b]++] = a;
            }
        }
        int[] offsets = new int[n + 1];
        int[] out = new int[raw.length];
        int k = 0;
        for (int v = 0; v < n; v++) {
            offsets[v] = k;
            Arrays.sort(raw, start[v], start[v + 1]);
            for (int i = start[v]; i < start[v + 1]; i++) {
                if (i == start[v] || raw[i] != raw[i - 1]) {
                    out[k++] = raw[i];
                }
            }
        }
        offsets[n] = k;
        return new int[][]{offsets, Arrays.copyOf(out, k)};
    }
}
