package org.posegen.cli;

import java.io.PrintStream;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * StderrProgress on stderr for work that takes longer than 2 s ({@link #QUIET_MS}): nothing for quick
 * work, then a line every two seconds saying what runs, how far it is (when counted) and how long
 * it has taken. Only the command line reports (the editor has its own status bar).
 */
final class StderrProgress implements AutoCloseable {
    /** Quiet as long as a frame export is (the same 2 s). */
    static final long QUIET_MS = org.posegen.frames.Progress.QUIET_NANOS / 1_000_000;
    private static final ScheduledExecutorService TIMER = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "posegen-progress");
        t.setDaemon(true);
        return t;
    });
    /** Where progress goes; null when silent (in-process tests, the editor). */
    static volatile PrintStream sink;

    private final String what;
    private final long total;
    private final long start = System.nanoTime();
    private final AtomicLong done = new AtomicLong();
    private final ScheduledFuture<?> task;
    private volatile boolean spoke;

    private StderrProgress(String what, long total) {
        this.what = what;
        this.total = total;
        this.task = sink == null ? null : TIMER.scheduleAtFixedRate(this::report, QUIET_MS, 2000, TimeUnit.MILLISECONDS);
    }

    /** Starts reporting {@code what}; {@code total} steps, or 0 when not counted. */
    static StderrProgress start(String what, long total) {
        return new StderrProgress(what, total);
    }

    /** One more step done. */
    void step() {
        done.incrementAndGet();
    }

    private void report() {
        PrintStream s = sink;
        if (s == null) {
            return;
        }
        double secs = (System.nanoTime() - start) / 1e9;
        long d = done.get();
        s.println(total > 0
                ? String.format(Locale.ROOT, "posegen: %s: %d of %d (%.0f%%), %.0f s", what, d, total, 100.0 * d / total, secs)
                : String.format(Locale.ROOT, "posegen: %s... %.0f s", what, secs));
        s.flush();
        spoke = true;
    }

    @Override
    public void close() {
        if (task != null) {
            task.cancel(false);
        }
        PrintStream s = sink;
        if (spoke && s != null) {
            s.println(String.format(Locale.ROOT, "posegen: %s: done in %.1f s", what, (System.nanoTime() - start) / 1e9));
            s.flush();
        }
    }
}
