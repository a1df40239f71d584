package org.posegen.parts;

/**
 * Keeps each part in one piece: every 8-connected piece of a part but its largest goes to the part
 * that borders it most (a piece bordering no other part, an island of the picture, stays; so does a
 * piece holding an anchored pixel, such as the body part's coat below a forearm laid across it).
 */
final class PartCleanup {
    private PartCleanup() {
    }

    static void keepConnected(short[] labels, int w, int h, int parts) {
        keepConnected(labels, w, h, parts, null);
    }

    /** As {@link #keepConnected(short[], int, int, int)}, but pieces with a pixel where {@code anchored} is true stay. */
    static void keepConnected(short[] labels, int w, int h, int parts, boolean[] anchored) {
        int[] comp = new int[labels.length];
        int[] order1 = new int[labels.length]; // every piece's pixels, piece after piece
        java.util.List<int[]> pieces = pieces(labels, w, h, comp, order1);
        int[] largest = new int[parts];
        java.util.Arrays.fill(largest, -1);
        for (int id = 0; id < pieces.size(); id++) {
            int l = pieces.get(id)[0];
            if (largest[l] < 0 || pieces.get(id)[1] > pieces.get(largest[l])[1]) {
                largest[l] = id;
            }
        }
        // smallest pieces first, so a piece inside a piece that moves follows it
        Integer[] order = new Integer[pieces.size()];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        java.util.Arrays.sort(order, (a, b) -> Integer.compare(pieces.get(a)[1], pieces.get(b)[1]));
        int[] border = new int[parts];
        for (int id : order) {
            int[] piece = pieces.get(id);
            if (largest[piece[0]] == id) {
                continue;
            }
            java.util.Arrays.fill(border, 0);
            short own = labels[piece[2]];
            int[] members = java.util.Arrays.copyOfRange(order1, piece[3], piece[3] + piece[1]);
            if (anchored != null && java.util.Arrays.stream(members).anyMatch(u -> anchored[u])) {
                continue;
            }
            for (int u : members) {
                int ux = u % w, uy = u / w;
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int x = ux + dx, y = uy + dy;
                        if (x >= 0 && y >= 0 && x < w && y < h) {
                            int l = labels[y * w + x];
                            if (l >= 0 && l != own && comp[y * w + x] != id) {
                                border[l]++;
                            }
                        }
                    }
                }
            }
            int best = -1;
            for (int p = 0; p < parts; p++) {
                if (border[p] > 0 && (best < 0 || border[p] > border[best])) {
                    best = p;
                }
            }
            if (best >= 0) {
                for (int u : members) {
                    labels[u] = (short) best;
                }
            }
        }
    }

    /**
     * The 8-connected pieces of each part: {label, size, start pixel, offset in {@code order1}} each;
     * {@code comp} gets each labelled pixel's piece, {@code order1} every piece's pixels, piece after piece
     * (both picture-sized).
     */
    static java.util.List<int[]> pieces(short[] labels, int w, int h, int[] comp, int[] order1) {
        java.util.Arrays.fill(comp, -1);
        int[] queue = new int[labels.length];
        java.util.List<int[]> pieces = new java.util.ArrayList<>(); // {label, size, start pixel, offset in order1}
        int filled = 0;
        for (int s = 0; s < labels.length; s++) {
            if (labels[s] < 0 || comp[s] >= 0) {
                continue;
            }
            int id = pieces.size();
            int head = 0, tail = 0;
            queue[tail++] = s;
            comp[s] = id;
            while (head < tail) {
                int u = queue[head++];
                int ux = u % w, uy = u / w;
                for (int dy = -1; dy <= 1; dy++) {
                    int y = uy + dy;
                    if (y < 0 || y >= h) {
                        continue;
                    }
                    for (int dx = -1; dx <= 1; dx++) {
                        int x = ux + dx;
                        int v = y * w + x;
                        if (x >= 0 && x < w && comp[v] < 0 && labels[v] == labels[s]) {
                            comp[v] = id;
                            queue[tail++] = v;
                        }
                    }
                }
            }
            System.arraycopy(queue, 0, order1, filled, tail);
            pieces.add(new int[]{labels[s], tail, s, filled});
            filled += tail;
        }
        return pieces;
    }
}
