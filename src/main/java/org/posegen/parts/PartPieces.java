package org.posegen.parts;

import java.util.List;

/**
 * How many separate (8-connected) pieces each part of a part map has. The automatic map keeps a
 * part in one piece, save an island of the picture or a piece under a limb laid across the body; a
 * map in many pieces (made by hand or by another program) tears apart when posed, each piece moving
 * with its part's bones. Stateless.
 */
public final class PartPieces {
    /** A part in more pieces than this is named by {@link #scattered}. */
    public static final int MANY = 8;

    private PartPieces() {
    }

    /** The number of pieces of each part (0 for a part without pixels); labels row by row, -1 for none. */
    public static int[] counts(short[] labels, int width, int height, int partCount) {
        if (labels.length != width * height) {
            throw new IllegalArgumentException("labels have " + labels.length + " pixels, not " + width + "x" + height);
        }
        int[] n = new int[partCount];
        for (int[] piece : PartCleanup.pieces(labels, width, height, new int[labels.length], new int[labels.length])) {
            n[piece[0]]++;
        }
        return n;
    }

    /**
     * The parts in more than {@value #MANY} pieces, as "NAME (N pieces)", most pieces first; empty
     * when there are none.
     */
    public static List<String> scattered(short[] labels, int width, int height, List<String> partNames) {
        int[] n = counts(labels, width, height, partNames.size());
        return java.util.stream.IntStream.range(0, n.length).filter(p -> n[p] > MANY).boxed()
                .sorted((a, b) -> Integer.compare(n[b], n[a]))
                .map(p -> partNames.get(p) + " (" + n[p] + " pieces)").toList();
    }
}
