package org.posegen.parts;

import java.util.Arrays;

/**
 * The minimum cut between two sets of cells of a small 8-connected grid (Boykov and Kolmogorov's
 * max-flow: two search trees grown from the source and the sink cells, augmented along each path
 * where they meet, orphans re-adopted rather than the trees rebuilt). The grid is {@code width} x
 * {@code height} cells row by row; a cell takes part when {@link #include included}, the capacity of
 * each of its 8 steps is set with {@link #capacity} (symmetric, in any unit), and a cell fixed to
 * the source or the sink ({@link #fix}) is joined to it by an unbreakable link. After {@link #solve}
 * {@link #sourceSide} tells on which side of the cheapest cut each cell lies (a cell no path joins
 * to the source lies on the sink's side). Single use, not thread-safe; arrays sized by the grid.
 */
final class GridMinCut {
    /** Step k goes dx[k], dy[k]; step k ^ 1 is its reverse. */
    static final int[] DX = {1, -1, 0, 0, 1, -1, 1, -1};
    static final int[] DY = {0, 0, 1, -1, 1, -1, -1, 1};
    private static final byte FREE = 0, SOURCE = 1, SINK = 2;
    private static final int ROOT = -2, NO_PARENT = -1;
    private static final float EMPTY = 1e-9f;

    private final int width, height;
    private final int[] offset = new int[8];
    private final boolean[] included;
    private final float[] residual; // per cell and step: what can still flow from the cell along the step
    private final byte[] tree;
    private final int[] parent; // the step from a cell to its parent, ROOT or NO_PARENT
    private final int[] queue;
    private final boolean[] queued;
    private final int[] stamp; // when the cell's distance to its root was last known
    private final int[] depth; // that distance, in steps
    private int time = 1;
    private int head, tail;
    private int[] orphans = new int[64];
    private int orphanCount;

    GridMinCut(int width, int height) {
        this.width = width;
        this.height = height;
        int n = width * height;
        for (int k = 0; k < 8; k++) {
            offset[k] = DY[k] * width + DX[k];
        }
        included = new boolean[n];
        residual = new float[8 * n];
        tree = new byte[n];
        parent = new int[n];
        Arrays.fill(parent, NO_PARENT);
        queue = new int[n + 1];
        queued = new boolean[n];
        stamp = new int[n];
        depth = new int[n];
    }

    /** Makes cell (x, y) part of the graph. */
    void include(int x, int y) {
        included[y * width + x] = true;
    }

    boolean included(int x, int y) {
        return x >= 0 && y >= 0 && x < width && y < height && included[y * width + x];
    }

    /** Sets the capacity of the step k from (x, y) and of its reverse; both cells must be included. */
    void capacity(int x, int y, int k, float c) {
        int i = y * width + x, j = i + offset[k];
        residual[8 * i + k] = c;
        residual[8 * j + (k ^ 1)] = c;
    }

    /** Joins included cell (x, y) to the source ({@code source} true) or the sink for good. */
    void fix(int x, int y, boolean source) {
        int i = y * width + x;
        tree[i] = source ? SOURCE : SINK;
        parent[i] = ROOT;
        if (!queued[i]) {
            push(i);
        }
    }

    /** True when cell (x, y) lies on the source's side of the minimum cut (after {@link #solve}). */
    boolean sourceSide(int x, int y) {
        return tree[y * width + x] == SOURCE;
    }

    /** Pushes the largest flow from the source cells to the sink cells; returns its size (the cut's cost). */
    double solve() {
        double flow = 0;
        while (head != tail) {
            int p = queue[head];
            if (tree[p] == FREE) {
                pop();
                continue;
            }
            int from = -1, step = -1; // the source-tree cell and its step into the sink tree
            int x = p % width, y = p / width;
            for (int k = 0; k < 8 && from < 0; k++) {
                int xq = x + DX[k], yq = y + DY[k];
                if (xq < 0 || yq < 0 || xq >= width || yq >= height) {
                    continue;
                }
                int q = p + offset[k];
                if (!included[q]) {
                    continue;
                }
                boolean open = tree[p] == SOURCE ? residual[8 * p + k] > EMPTY : residual[8 * q + (k ^ 1)] > EMPTY;
                if (!open) {
                    continue;
                }
                if (tree[q] == FREE) {
                    tree[q] = tree[p];
                    parent[q] = k ^ 1;
                    if (!queued[q]) {
                        push(q);
                    }
                } else if (tree[q] != tree[p]) {
                    from = tree[p] == SOURCE ? p : q;
                    step = tree[p] == SOURCE ? k : k ^ 1;
                }
            }
            if (from < 0) {
                pop();
                continue;
            }
            flow += augment(from, step);
            time++;
            adopt();
        }
        return flow;
    }

    /** Sends the path's bottleneck along source root .. from -step-> to .. sink root; saturated links leave orphans. */
    private float augment(int from, int step) {
        int to = from + offset[step];
        float least = residual[8 * from + step];
        for (int u = from; parent[u] != ROOT; u = u + offset[parent[u]]) {
            least = Math.min(least, residual[8 * (u + offset[parent[u]]) + (parent[u] ^ 1)]);
        }
        for (int u = to; parent[u] != ROOT; u = u + offset[parent[u]]) {
            least = Math.min(least, residual[8 * u + parent[u]]);
        }
        send(from, step, least);
        for (int u = from; parent[u] != ROOT; ) {
            int d = parent[u], q = u + offset[d];
            if (send(q, d ^ 1, least)) {
                orphan(u);
            }
            u = q;
        }
        for (int u = to; parent[u] != ROOT; ) {
            int d = parent[u], q = u + offset[d];
            if (send(u, d, least)) {
                orphan(u);
            }
            u = q;
        }
        return least;
    }

    /** Moves f along step k from cell i; true when the step is then saturated. */
    private boolean send(int i, int k, float f) {
        int j = i + offset[k];
        residual[8 * i + k] -= f;
        residual[8 * j + (k ^ 1)] += f;
        if (residual[8 * i + k] <= EMPTY) {
            residual[8 * i + k] = 0;
            return true;
        }
        return false;
    }

    private void orphan(int u) {
        parent[u] = NO_PARENT;
        if (orphanCount == orphans.length) {
            orphans = Arrays.copyOf(orphans, 2 * orphans.length);
        }
        orphans[orphanCount++] = u;
    }

    /** Gives each orphan a new parent of its tree still joined to a root, or frees it (its children become orphans). */
    private void adopt() {
        while (orphanCount > 0) {
            int u = orphans[--orphanCount];
            byte t = tree[u];
            int x = u % width, y = u / width;
            int found = -1, best = Integer.MAX_VALUE;
            for (int k = 0; k < 8; k++) {
                int xq = x + DX[k], yq = y + DY[k];
                if (xq < 0 || yq < 0 || xq >= width || yq >= height) {
                    continue;
                }
                int q = u + offset[k];
                if (included[q] && tree[q] == t && open(t, u, q, k)) {
                    int d = rootDepth(q);
                    if (d < best) {
                        best = d;
                        found = k;
                    }
                }
            }
            if (found >= 0) {
                parent[u] = found;
                stamp[u] = time;
                depth[u] = best + 1;
                continue;
            }
            for (int k = 0; k < 8; k++) {
                int xq = x + DX[k], yq = y + DY[k];
                if (xq < 0 || yq < 0 || xq >= width || yq >= height) {
                    continue;
                }
                int q = u + offset[k];
                if (!included[q] || tree[q] != t) {
                    continue;
                }
                if (open(t, u, q, k) && !queued[q]) {
                    push(q);
                }
                if (parent[q] >= 0 && q + offset[parent[q]] == u) {
                    orphan(q);
                }
            }
            tree[u] = FREE;
        }
    }

    /** True when flow can pass between tree t's cell q and its neighbour u (q toward u in the source tree). */
    private boolean open(byte t, int u, int q, int k) {
        return t == SOURCE ? residual[8 * q + (k ^ 1)] > EMPTY : residual[8 * u + k] > EMPTY;
    }

    /**
     * Steps from q up to its tree's root, or {@link Integer#MAX_VALUE} when the way up ends at an
     * orphan; the cells passed remember their depth for the rest of this round of adoptions.
     */
    private int rootDepth(int q) {
        int d = 0, u = q;
        while (true) {
            if (stamp[u] == time) {
                d += depth[u];
                break;
            }
            if (parent[u] == ROOT) {
                stamp[u] = time;
                depth[u] = 0;
                break;
            }
            if (parent[u] == NO_PARENT) {
                return Integer.MAX_VALUE;
            }
            d++;
            u = u + offset[parent[u]];
        }
        for (int v = q, dv = d; stamp[v] != time; v = v + offset[parent[v]], dv--) {
            stamp[v] = time;
            depth[v] = dv;
        }
        return d;
    }

    private void push(int i) {
        queue[tail] = i;
        tail = (tail + 1) % queue.length;
        queued[i] = true;
    }

    private void pop() {
        queued[queue[head]] = false;
        head = (head + 1) % queue.length;
    }
}
