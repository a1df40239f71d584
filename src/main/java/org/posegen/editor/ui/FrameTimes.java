package org.posegen.editor.ui;

import java.util.Arrays;

/** The durations of the last frames drawn, in nanoseconds; adding does not allocate. */
final class FrameTimes {
    private final long[] ring;
    private int count;
    private int next;
    private long total;

    FrameTimes(int capacity) {
        ring = new long[capacity];
    }

    void add(long nanos) {
        ring[next] = nanos;
        next = (next + 1) % ring.length;
        count = Math.min(count + 1, ring.length);
        total++;
    }

    /** Frames drawn since construction. */
    long total() {
        return total;
    }

    void clear() {
        count = 0;
        next = 0;
    }

    /** The last {@code n} (or fewer) durations, oldest first, in a new array. */
    long[] last(int n) {
        int k = Math.min(n, count);
        long[] r = new long[k];
        for (int i = 0; i < k; i++) {
            r[i] = ring[Math.floorMod(next - k + i, ring.length)];
        }
        return r;
    }

    /** Median of the last {@code n} durations in milliseconds, or NaN if none. */
    double medianMillis(int n) {
        long[] r = last(n);
        if (r.length == 0) {
            return Double.NaN;
        }
        Arrays.sort(r);
        return r[r.length / 2] / 1e6;
    }
}
