package org.posegen.parts;

/**
 * The part map: for every pixel of a picture the part it belongs to, or {@link #NONE} for a fully
 * transparent pixel; every pixel with alpha above 0 is in exactly one part. Carries the
 * {@link PartGroups} it was made for and the blend band at each part's joint. Immutable (the label
 * array is owned; {@link #labels()} is not to be modified).
 */
public final class PartMap {
    /** The label of a pixel in no part (alpha 0). */
    public static final short NONE = -1;

    private final int width;
    private final int height;
    private final short[] labels;
    private final PartGroups groups;
    private final double[] bandRadius;

    PartMap(int width, int height, short[] labels, PartGroups groups, double[] bandRadius) {
        this.width = width;
        this.height = height;
        this.labels = labels;
        this.groups = groups;
        this.bandRadius = bandRadius;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    public PartGroups groups() {
        return groups;
    }

    public int partCount() {
        return groups.partCount();
    }

    /** The part of pixel (x, y), or {@link #NONE}. */
    public int partAt(int x, int y) {
        return labels[y * width + x];
    }

    /** Labels row by row (part number or {@link #NONE}); shared, do not modify. */
    public short[] labels() {
        return labels;
    }

    /**
     * The radius, in picture pixels, of the blend band at part {@code p}'s joint: around the joint
     * point the part and its parent part overlap and blend (0 for the body part, which has no joint).
     */
    public double bandRadius(int p) {
        return bandRadius[p];
    }

    /**
     * How much of part {@code q}'s bones a vertex of part {@code p} at (x, y) takes, 0..1: 1 within
     * the blend band of the joint between p and q (q the parent or a child part of p), falling
     * smoothly to 0 at twice the band radius, 0 for parts that do not share a joint or p itself.
     */
    public double bandShare(int p, int q, double x, double y) {
        int child;
        if (groups.parentPart(q) == p) {
            child = q;
        } else if (groups.parentPart(p) == q) {
            child = p;
        } else {
            return 0;
        }
        double r = bandRadius[child];
        if (!(r > 0)) {
            return 0;
        }
        double[] j = groups.joint(child);
        double d = Math.hypot(x - j[0], y - j[1]);
        if (d <= r) {
            return 1;
        }
        if (d >= 2 * r) {
            return 0;
        }
        double t = (2 * r - d) / r; // 1 at r, 0 at 2r
        return t * t * (3 - 2 * t);
    }

    /**
     * This map with other labels (a part map edited by hand): the same parts and blend bands, the
     * labels copied.
     *
     * @throws IllegalArgumentException if the labels are not one per pixel, or name no part
     */
    public PartMap relabelled(short[] newLabels) {
        if (newLabels.length != labels.length) {
            throw new IllegalArgumentException("part labels have " + newLabels.length + " pixels, the map " + labels.length);
        }
        int n = partCount();
        for (int i = 0; i < newLabels.length; i++) {
            if (newLabels[i] < NONE || newLabels[i] >= n) {
                throw new IllegalArgumentException("pixel " + i + " has part " + newLabels[i] + ", the map has " + n + " parts");
            }
            if ((newLabels[i] == NONE) != (labels[i] == NONE)) {
                throw new IllegalArgumentException("pixel " + i + (labels[i] == NONE ? " is transparent" : " is opaque")
                        + " but labelled " + (newLabels[i] == NONE ? "none" : "part " + newLabels[i]));
            }
        }
        return new PartMap(width, height, newLabels.clone(), groups, bandRadius);
    }

    /** Pixel counts per part. */
    public int[] areas() {
        int[] a = new int[partCount()];
        for (short l : labels) {
            if (l >= 0) {
                a[l]++;
            }
        }
        return a;
    }
}
