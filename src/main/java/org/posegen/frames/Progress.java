package org.posegen.frames;

import java.io.PrintWriter;

/** Reports frames done; {@link #NONE} says nothing. */
public interface Progress {
    Progress NONE = (done, total) -> { };
    /** A run of fewer frames than asked for reports once it has taken this long (2 s). */
    long QUIET_NANOS = 2_000_000_000L;

    /** Called after each frame: {@code done} of {@code total} written. */
    void frameDone(int done, int total);

    /**
     * One line on {@code err} rewritten in place ("frame 12/48") at most ten times a second, ended by
     * a newline after the last frame; for exports of at least {@code minFrames} frames, and for
     * shorter ones once they have taken {@value #QUIET_NANOS} ns (a few huge frames).
     */
    static Progress line(PrintWriter err, String what, int minFrames) {
        long[] last = {0};
        long start = System.nanoTime();
        return (done, total) -> {
            long now = System.nanoTime();
            if (total < minFrames && now - start < QUIET_NANOS) {
                return;
            }
            if (done == total || now - last[0] > 100_000_000L) {
                last[0] = now;
                err.print("\r" + what + " frame " + done + "/" + total);
                if (done == total) {
                    err.println();
                }
                err.flush();
            }
        };
    }
}
