package org.posegen.frames;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;

import org.junit.jupiter.api.Test;

/** The frame progress line: long runs report at once, short ones only when their frames are slow. */
class ProgressTest {
    @Test
    void aLongRunReportsEachFrameAndEndsTheLine() {
        StringWriter s = new StringWriter();
        Progress p = Progress.line(new PrintWriter(s), "walk.gif", 3);
        p.frameDone(1, 3);
        p.frameDone(3, 3);
        assertTrue(s.toString().startsWith("\rwalk.gif frame 1/3"), s.toString());
        assertTrue(s.toString().endsWith("\rwalk.gif frame 3/3" + System.lineSeparator()), s.toString());
    }

    @Test
    void aShortRunSaysNothingUntilItHasTakenAWhile() throws InterruptedException {
        StringWriter s = new StringWriter();
        Progress p = Progress.line(new PrintWriter(s), "big.gif", 30);
        p.frameDone(1, 4);
        assertEquals("", s.toString(), "quick frames of a short run: no line");
        Thread.sleep(Progress.QUIET_NANOS / 1_000_000 + 100);
        p.frameDone(2, 4);
        assertEquals("\rbig.gif frame 2/4", s.toString(), "slow frames (huge ones) are reported");
    }
}
