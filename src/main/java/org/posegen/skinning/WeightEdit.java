package org.posegen.skinning;

import java.util.Arrays;

/**
 * One undoable change to a weight map: for a set of vertices, their whole weight rows before and
 * after. {@link WeightBrush#dab} returns one per dab; {@link #then} folds the dabs of one drag into
 * a single edit (the first before, the last after of every vertex), which is what an editor's undo
 * step holds. Immutable. After {@link #undo} or {@link #redo} the owner of the weights must
 * refresh what it derives from them (e.g. {@code RiggedCharacter.setWeights(weights)}, which
 * rebuilds the influences and the draw order).
 */
public final class WeightEdit {
    private final int boneCount;
    private final int[] vertices;
    private final float[] before;
    private final float[] after;

    /**
     * An edit of the given vertices (ascending, no repeats) with their rows before and after,
     * {@code boneCount} floats per vertex in the order of {@code vertices}; the arrays are taken over.
     */
    WeightEdit(int boneCount, int[] vertices, float[] before, float[] after) {
        if (before.length != vertices.length * boneCount || after.length != before.length) {
            throw new IllegalArgumentException("edit rows have " + before.length + " and " + after.length
                    + " floats, need " + vertices.length + " x " + boneCount);
        }
        this.boneCount = boneCount;
        this.vertices = vertices;
        this.before = before;
        this.after = after;
    }

    /** An edit that changes nothing. */
    public static WeightEdit empty(int boneCount) {
        return new WeightEdit(boneCount, new int[0], new float[0], new float[0]);
    }

    /** True when no vertex changes. */
    public boolean isEmpty() {
        return vertices.length == 0;
    }

    /** Number of changed vertices. */
    public int size() {
        return vertices.length;
    }

    /** The changed vertices, ascending, as a new array. */
    public int[] vertices() {
        return vertices.clone();
    }

    /** Bones per row. */
    public int boneCount() {
        return boneCount;
    }

    /** The weight of bone {@code b} at the {@code i}-th changed vertex before the edit. */
    public float before(int i, int b) {
        return before[i * boneCount + b];
    }

    /** The weight of bone {@code b} at the {@code i}-th changed vertex after the edit. */
    public float after(int i, int b) {
        return after[i * boneCount + b];
    }

    /** Puts the before rows back into {@code w}. */
    public void undo(Weights w) {
        write(w, before);
    }

    /** Puts the after rows into {@code w} again. */
    public void redo(Weights w) {
        write(w, after);
    }

    /**
     * This edit followed by {@code later}, as one edit: each vertex's row before this (or before
     * {@code later} if this did not touch it) and after {@code later} (or after this).
     */
    public WeightEdit then(WeightEdit later) {
        if (later.boneCount != boneCount) {
            throw new IllegalArgumentException("edits have " + boneCount + " and " + later.boneCount + " bones");
        }
        if (later.isEmpty()) {
            return this;
        }
        if (isEmpty()) {
            return later;
        }
        int nb = boneCount;
        int[] a = vertices, b = later.vertices;
        int[] merged = new int[a.length + b.length];
        float[] mb = new float[merged.length * nb];
        float[] ma = new float[merged.length * nb];
        int i = 0, j = 0, k = 0;
        while (i < a.length || j < b.length) {
            int va = i < a.length ? a[i] : Integer.MAX_VALUE;
            int vb = j < b.length ? b[j] : Integer.MAX_VALUE;
            if (va < vb) {
                System.arraycopy(before, i * nb, mb, k * nb, nb);
                System.arraycopy(after, i * nb, ma, k * nb, nb);
                merged[k++] = va;
                i++;
            } else if (vb < va) {
                System.arraycopy(later.before, j * nb, mb, k * nb, nb);
                System.arraycopy(later.after, j * nb, ma, k * nb, nb);
                merged[k++] = vb;
                j++;
            } else {
                System.arraycopy(before, i * nb, mb, k * nb, nb);
                System.arraycopy(later.after, j * nb, ma, k * nb, nb);
                merged[k++] = va;
                i++;
                j++;
            }
        }
        return new WeightEdit(nb, Arrays.copyOf(merged, k), Arrays.copyOf(mb, k * nb), Arrays.copyOf(ma, k * nb));
    }

    private void write(Weights w, float[] rows) {
        if (w.boneCount() != boneCount) {
            throw new IllegalArgumentException("weights have " + w.boneCount() + " bones, the edit " + boneCount);
        }
        float[] values = w.values();
        for (int i = 0; i < vertices.length; i++) {
            if (vertices[i] >= w.vertexCount()) {
                throw new IllegalArgumentException("edit touches vertex " + vertices[i] + ", the weights have "
                        + w.vertexCount());
            }
            System.arraycopy(rows, i * boneCount, values, vertices[i] * boneCount, boneCount);
        }
    }
}
