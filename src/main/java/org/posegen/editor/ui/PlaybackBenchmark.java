package org.posegen.editor.ui;

import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;

import javax.swing.JComponent;

import org.posegen.animation.Clip;
import org.posegen.editor.Playback;
import org.posegen.io.ClipIO;

/**
 * Measures playback in the editor's real drawing path, part of the {@code --frame-times} run: the
 * stored {@code walk} clip opened onto the timeline, then frame after frame the playhead set to the
 * frame's time and the view painted at once (pose at t, deform, upload, render, read back, blit),
 * each frame timed; once plain and once with the onion skin; then the clip played in real time by
 * the timeline's timer for a few seconds, counting the frames the view painted. Runs on a thread
 * other than the event thread and drives the window through it.
 */
final class PlaybackBenchmark {
    /** Seconds of real-time playing. */
    static final double PLAY_SECONDS = 3;

    /** The measurements: frame times in nanoseconds, the painted frames while playing in real time. */
    record Result(String clip, double fps, long[] frames, long[] onionFrames, long painted, double seconds) {
        static double median(long[] a) {
            long[] s = a.clone();
            Arrays.sort(s);
            return s.length == 0 ? Double.NaN : s[s.length / 2] / 1e6;
        }

        String report() {
            return String.format(Locale.ROOT,
                    "  playback of clip '%s' at %.0f fps (%d frames each; seek + pose + deform + upload + render + readback + blit):%n"
                            + "    median %.1f ms (%.0f fps), max %.1f ms; with onion skin median %.1f ms (%.0f fps)%n"
                            + "    real-time play for %.1f s: %d frames painted (%.1f per second; the clip asks %.0f)",
                    clip, fps, frames.length, median(frames), 1000 / median(frames),
                    Arrays.stream(frames).max().orElse(0) / 1e6, median(onionFrames), 1000 / median(onionFrames),
                    seconds, painted, painted / seconds, fps);
        }
    }

    private PlaybackBenchmark() {
    }

    static Result run(EditorWindow w, int frames) {
        TimelineCommands t = w.commands().timeline();
        SceneView view = w.view();
        EditorApp.onEdt(() -> {
            w.commands().setTool(w.commands().rotateCcwTool);
            t.clips().openClip(ClipIO.locate("walk"));
        });
        Clip clip = get(() -> t.clips().timeline().toClip());
        long[] plain = new long[frames];
        long[] onion = new long[frames];
        step(view, t.playback(), clip, new long[Math.min(60, frames)]); // warm up
        step(view, t.playback(), clip, plain);
        EditorApp.onEdt(() -> view.onion().setShown(true));
        step(view, t.playback(), clip, onion);
        EditorApp.onEdt(() -> view.onion().setShown(false));

        AtomicLong before = new AtomicLong();
        EditorApp.onEdt(() -> {
            t.playback().seek(0);
            before.set(view.frameTimes().total());
            t.playPause();
            w.timeline().refresh();
        });
        long start = System.nanoTime();
        try {
            Thread.sleep((long) (PLAY_SECONDS * 1000));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        long painted = get(() -> {
            t.playback().pause();
            return view.frameTimes().total() - before.get();
        });
        double seconds = (System.nanoTime() - start) / 1e9;
        return new Result(clip.name(), clip.fps(), plain, onion, painted, seconds);
    }

    /** Sets the playhead to frame after frame of the clip and paints the view at once, timing each into {@code out}. */
    private static void step(SceneView view, Playback p, Clip clip, long[] out) {
        JComponent panel = view.component();
        for (int k = 0; k < out.length; k++) {
            double time = clip.frameTime(k % clip.frameCount());
            int kk = k;
            EditorApp.onEdt(() -> {
                long t0 = System.nanoTime();
                p.seek(time);
                panel.paintImmediately(0, 0, panel.getWidth(), panel.getHeight());
                out[kk] = System.nanoTime() - t0;
            });
        }
    }

    private static <T> T get(java.util.function.Supplier<T> s) {
        java.util.concurrent.atomic.AtomicReference<T> ref = new java.util.concurrent.atomic.AtomicReference<>();
        EditorApp.onEdt(() -> ref.set(s.get()));
        return ref.get();
    }
}
