package org.posegen.parts;

/**
 * A change of a part map's labels: which pixels (index y * width + x) change, from which part to
 * which, so it can be applied and taken back on a label array. Made by {@link PartBrush} and
 * {@link PartCut}; pixels listed once, in increasing order. Immutable.
 */
public final class PartRelabel {
    private final int[] pixels;
    private final short[] before;
    private final short[] after;

    private PartRelabel(int[] pixels, short[] before, short[] after) {
        this.pixels = pixels;
        this.before = before;
        this.after = after;
    }

    /**
     * The change from {@code from} to {@code to} (two label arrays of one picture), listing the
     * pixels where they differ.
     */
    public static PartRelabel between(short[] from, short[] to) {
        if (from.length != to.length) {
            throw new IllegalArgumentException("label arrays of " + from.length + " and " + to.length + " pixels");
        }
        int n = 0;
        for (int i = 0; i < from.length; i++) {
            n += from[i] != to[i] ? 1 : 0;
        }
        int[] px = new int[n];
        short[] b = new short[n], a = new short[n];
        int k = 0;
        for (int i = 0; i < from.length; i++) {
            if (from[i] != to[i]) {
                px[k] = i;
                b[k] = from[i];
                a[k++] = to[i];
            }
        }
        return new PartRelabel(px, b, a);
    }

    /** True when no pixel changes. */
    public boolean isEmpty() {
        return pixels.length == 0;
    }

    /** How many pixels change. */
    public int size() {
        return pixels.length;
    }

    /** Writes the labels after ({@code redo}) or before the change into {@code labels}. */
    public void apply(short[] labels, boolean redo) {
        short[] v = redo ? after : before;
        for (int k = 0; k < pixels.length; k++) {
            labels[pixels[k]] = v[k];
        }
    }

    /** The parts that lose or receive pixels, in increasing order. */
    public int[] partsInvolved() {
        java.util.BitSet seen = new java.util.BitSet();
        for (int k = 0; k < pixels.length; k++) {
            seen.set(before[k]);
            seen.set(after[k]);
        }
        return seen.stream().toArray();
    }
}
