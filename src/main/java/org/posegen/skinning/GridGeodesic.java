package org.posegen.skinning;

import java.util.Arrays;

import org.posegen.math.Geometry;

/**
 * Distances from a bone's segment to the cells of a {@link ShapeGrid}, measured along paths that
 * stay inside the opaque cells: a Dijkstra run bounded by a distance limit, over a 16-neighbour
 * grid (straight, diagonal and knight steps with their exact lengths, so a straight stretch is
 * within about 3% of the Euclidean distance). A step is allowed only when the cells its line
 * passes through are opaque (for a diagonal step one of the two corner cells suffices), so a path
 * never jumps a transparent gap. Seeds are the opaque cells along the segment, each starting with
 * its exact distance to the segment.
 *
 * <p>Holds its scratch (a distance and a list slot per cell, and a heap) and reuses it from run to
 * run; not thread-safe, one per thread.
 */
final class GridGeodesic {
    /** Cells within this many cell sides of a segment seed it. */
    private static final double SEED_RADIUS_CELLS = 1.5;
    /** Steps 0..3 straight, 4..7 diagonal (one corner cell needed), 8..15 knight (both cells needed). */
    private static final int DIAGONALS_FROM = 4;
    private static final int KNIGHTS_FROM = 8;

    private final ShapeGrid grid;
    private final float[] dist;
    private final FloatIntHeap heap;
    private final int[] touched;
    private int touchedCount;
    private final int[] step = new int[16];
    private final int[] via1 = new int[16];
    private final int[] via2 = new int[16];
    private final float[] length = new float[16];

    GridGeodesic(ShapeGrid grid) {
        this.grid = grid;
        int cells = grid.cellCount();
        this.dist = new float[cells];
        Arrays.fill(dist, Float.POSITIVE_INFINITY);
        this.heap = new FloatIntHeap(1024);
        this.touched = new int[cells];
        int s = grid.stride;
        float f = grid.factor;
        int k = 0;
        int[][] straight = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (int[] d : straight) {
            step[k] = d[0] + d[1] * s;
            length[k++] = f;
        }
        int[][] diagonal = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
        for (int[] d : diagonal) {
            step[k] = d[0] + d[1] * s;
            via1[k] = d[0];
            via2[k] = d[1] * s;
            length[k++] = (float) (f * Math.sqrt(2));
        }
        int[][] knight = {{1, 2}, {-1, 2}, {1, -2}, {-1, -2}, {2, 1}, {2, -1}, {-2, 1}, {-2, -1}};
        for (int[] d : knight) {
            int dx = d[0], dy = d[1];
            step[k] = dx + dy * s;
            if (Math.abs(dy) == 2) {
                int sy = Integer.signum(dy);
                via1[k] = sy * s;           // (0, sy)
                via2[k] = dx + sy * s;      // (dx, sy)
            } else {
                int sx = Integer.signum(dx);
                via1[k] = sx;               // (sx, 0)
                via2[k] = sx + dy * s;      // (sx, dy)
            }
            length[k++] = (float) (f * Math.sqrt(5));
        }
    }

    /**
     * Distances of the last run, picture pixels per padded cell: exact (up to the grid) where at
     * most the run's limit, {@code +Infinity} where not reached. Shared; do not modify.
     */
    float[] distances() {
        return dist;
    }

    /**
     * Measures from segment (ax, ay)-(bx, by) (picture pixels) up to {@code limit} pixels. Seeds
     * are the opaque cells within 1.5 cell sides of the segment; a segment that misses the opaque
     * area altogether is seeded from the opaque cells nearest to it instead.
     *
     * @return false when nothing lies within the limit
     */
    boolean run(double ax, double ay, double bx, double by, double limit) {
        clear();
        double radius = SEED_RADIUS_CELLS * grid.factor;
        if (seed(ax, ay, bx, by, radius, limit, true) == 0) {
            double nearest = nearestOpaqueDistance(ax, ay, bx, by);
            if (nearest > limit || seed(ax, ay, bx, by, nearest + radius, limit, false) == 0) {
                return false;
            }
        }
        propagate(limit);
        return true;
    }

    /** Resets the cells the last run reached back to unreached. */
    private void clear() {
        for (int i = 0; i < touchedCount; i++) {
            dist[touched[i]] = Float.POSITIVE_INFINITY;
        }
        touchedCount = 0;
        heap.clear();
    }

    /**
     * Seeds the opaque cells within {@code maxDistance} (and the limit) of the segment, scanning only
     * the box around it when {@code boxOnly}, else the whole grid; returns how many.
     */
    private int seed(double ax, double ay, double bx, double by, double maxDistance, double limit, boolean boxOnly) {
        int f = grid.factor;
        int x0 = 0, y0 = 0, x1 = grid.width - 1, y1 = grid.height - 1;
        if (boxOnly) {
            x0 = Math.max(x0, (int) Math.floor((Math.min(ax, bx) - maxDistance) / f - 0.5));
            y0 = Math.max(y0, (int) Math.floor((Math.min(ay, by) - maxDistance) / f - 0.5));
            x1 = Math.min(x1, (int) Math.ceil((Math.max(ax, bx) + maxDistance) / f - 0.5));
            y1 = Math.min(y1, (int) Math.ceil((Math.max(ay, by) + maxDistance) / f - 0.5));
        }
        int seeded = 0;
        for (int cy = y0; cy <= y1; cy++) {
            double py = (cy + 0.5) * f;
            for (int cx = x0; cx <= x1; cx++) {
                int i = grid.index(cx, cy);
                if (!grid.opaque[i]) {
                    continue;
                }
                double d = Geometry.pointSegmentDistance((cx + 0.5) * f, py, ax, ay, bx, by);
                if (d <= maxDistance && d <= limit) {
                    dist[i] = (float) d;
                    touched[touchedCount++] = i;
                    heap.push((float) d, i);
                    seeded++;
                }
            }
        }
        return seeded;
    }

    private double nearestOpaqueDistance(double ax, double ay, double bx, double by) {
        double best = Double.POSITIVE_INFINITY;
        int f = grid.factor;
        for (int cy = 0; cy < grid.height; cy++) {
            double py = (cy + 0.5) * f;
            for (int cx = 0; cx < grid.width; cx++) {
                if (grid.opaque[grid.index(cx, cy)]) {
                    best = Math.min(best, Geometry.pointSegmentDistanceSq((cx + 0.5) * f, py, ax, ay, bx, by));
                }
            }
        }
        return Math.sqrt(best);
    }

    private void propagate(double limit) {
        boolean[] opaque = grid.opaque;
        float[] d = dist;
        float lim = (float) limit;
        while (!heap.isEmpty()) {
            int u = heap.peekValue();
            float du = heap.peekKey();
            heap.pop();
            if (du > d[u]) {
                continue; // a stale entry: u was reached more cheaply since
            }
            for (int k = 0; k < 16; k++) {
                int v = u + step[k];
                if (!opaque[v]) {
                    continue;
                }
                if (k >= KNIGHTS_FROM) {
                    if (!opaque[u + via1[k]] || !opaque[u + via2[k]]) {
                        continue;
                    }
                } else if (k >= DIAGONALS_FROM && !opaque[u + via1[k]] && !opaque[u + via2[k]]) {
                    continue;
                }
                float nd = du + length[k];
                if (nd < d[v] && nd <= lim) {
                    if (d[v] == Float.POSITIVE_INFINITY) {
                        touched[touchedCount++] = v;
                    }
                    d[v] = nd;
                    heap.push(nd, v);
                }
            }
        }
    }
}
