package org.posegen.cli;

import java.util.Arrays;
import java.util.Locale;

/** Repeated timing of one operation: warm-up runs, then measured runs, reported as median/min/max. */
final class Timing {
    private Timing() {
    }

    /** Runs {@code op} {@code warmup} times untimed, then {@code runs} times timed; returns milliseconds. */
    static double[] measure(int warmup, int runs, Runnable op) {
        for (int i = 0; i < warmup; i++) {
            op.run();
        }
        double[] ms = new double[runs];
        for (int i = 0; i < runs; i++) {
            long t0 = System.nanoTime();
            op.run();
            ms[i] = (System.nanoTime() - t0) / 1e6;
        }
        return ms;
    }

    static double median(double[] ms) {
        double[] s = ms.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }

    /** The bench line: {@code bench OPERATION tris=N bones=B median_ms=X min_ms=Y max_ms=Z}. */
    static String line(String op, int tris, int bones, double[] ms) {
        double min = Arrays.stream(ms).min().orElse(0), max = Arrays.stream(ms).max().orElse(0);
        return String.format(Locale.ROOT, "bench %s tris=%d bones=%d median_ms=%.3f min_ms=%.3f max_ms=%.3f",
                op, tris, bones, median(ms), min, max);
    }
}
