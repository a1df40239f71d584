package org.posegen.editor.ui;

import java.awt.Point;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.atomic.AtomicReference;

import javax.swing.JComponent;

import org.posegen.io.ProjectIO;
import org.posegen.editor.EditorSession;
import org.posegen.editor.ExportOptions;
import org.posegen.editor.document.Mode;
import org.posegen.editor.PoseLibrary;
import org.posegen.skinning.SkinningMethod;

/**
 * Measures the editor's real drawing path: synthetic mouse events dragging a bone with the rotate
 * tool are dispatched to the GL view, each followed by an immediate paint (deform, upload,
 * render, read back, blit), and the time of each frame is taken; then single interactions are
 * timed (skinning, a pose load, undo, export, fitting drags). Runs on a thread other than the
 * event thread and drives the window through it.
 */
final class EditorBenchmark {
    private static final String BONE = "upper_arm_l";

    /** The measurements. */
    record Result(String character, int triangles, int width, int height, String bone, long[] frames, long[] fitFrames,
                  Map<String, Double> interactions, String gl) {
        double median(long[] a) {
            long[] s = a.clone();
            Arrays.sort(s);
            return s.length == 0 ? Double.NaN : s[s.length / 2] / 1e6;
        }

        double min(long[] a) {
            return Arrays.stream(a).min().orElse(0) / 1e6;
        }

        double max(long[] a) {
            return Arrays.stream(a).max().orElse(0) / 1e6;
        }

        String report() {
            StringBuilder b = new StringBuilder();
            b.append(String.format(Locale.ROOT, "editor frame times: %s, %,d triangles, view %dx%d, %s%n", character, triangles,
                    width, height, gl));
            b.append(String.format(Locale.ROOT,
                    "  drag-rotate %s (%d frames; event + deform + upload + render + readback + blit): median %.1f ms (%.0f fps), min %.1f ms, max %.1f ms%n",
                    bone, frames.length, median(frames), 1000 / median(frames), min(frames), max(frames)));
            b.append(String.format(Locale.ROOT,
                    "  drag-joint fitting (%d frames): median %.1f ms (%.0f fps), min %.1f ms, max %.1f ms%n",
                    fitFrames.length, median(fitFrames), 1000 / median(fitFrames), min(fitFrames), max(fitFrames)));
            b.append("  interactions (ms, each including a repaint):");
            interactions.forEach((k, v) -> b.append(String.format(Locale.ROOT, "%n    %-34s %8.1f", k, v)));
            return b.toString();
        }
    }

    private EditorBenchmark() {
    }

    static Result run(EditorWindow w, int frames) {
        EditorSession model = w.model();
        SceneView view = w.view();
        JComponent panel = view.component();
        waitUntil(() -> panel.isShowing() && panel.getWidth() > 0 && model.isBound() && !model.binding().isBinding(), 30_000);
        onEdt(() -> {
            w.commands().setTool(w.commands().rotateCcwTool);
            view.fitPicture();
        });
        String character = call(() -> model.picture().getWidth() + "x" + model.picture().getHeight() + " picture");
        int tris = call(() -> model.mesh().triangleCount());
        int bone = call(() -> model.rig().indexOf(BONE) >= 0 ? model.rig().indexOf(BONE) : 0);
        String boneName = call(() -> model.rig().bone(bone).name());

        // Warm up the JIT and GL, then measure.
        drag(view, bone, Math.min(60, frames), null);
        long[] times = new long[frames];
        drag(view, bone, frames, times);

        Map<String, Double> inter = new LinkedHashMap<>();
        inter.put("undo the drag", timed(view, () -> w.commands().undo()));
        inter.put("redo the drag", timed(view, () -> w.commands().redo()));
        inter.put("rotate-tool click (3 degrees)", timed(view, () -> model.posing().rotateBone(bone, Math.toRadians(3), false)));
        PoseLibrary.Entry wave = call(() -> w.commands().pose().poses().stream().filter(e -> e.name().equals("wave")).findFirst()
                .orElse(w.commands().pose().poses().isEmpty() ? null : w.commands().pose().poses().get(0)));
        if (wave != null) {
            inter.put("load pose '" + wave.name() + "' (commit)", timed(view, () -> {
                w.commands().pose().loadPose(wave);
                w.commands().pose().animator().stop();
            }));
        }
        inter.put("reset to rest pose", timed(view, () -> {
            w.commands().pose().resetPose();
            w.commands().pose().animator().stop();
        }));
        inter.put("auto skinning, binary", timed(view, () -> {
            w.commands().skinning().autoSkinning(SkinningMethod.BINARY, Double.NaN);
            model.bindNow();
        }));
        inter.put("auto skinning, gaussian sigma 20", timed(view, () -> {
            w.commands().skinning().autoSkinning(SkinningMethod.GAUSSIAN, 20);
            model.bindNow();
        }));
        inter.put("auto skinning, contour sigma 20", timed(view, () -> {
            w.commands().skinning().autoSkinning(SkinningMethod.CONTOUR, 20);
            model.bindNow();
        }));
        inter.put("undo auto skinning (cached)", timed(view, () -> w.commands().undo()));
        inter.put("undo auto skinning again", timed(view, () -> w.commands().undo()));
        inter.put("undo auto skinning a third time", timed(view, () -> w.commands().undo()));

        // Fitting: drag the left hand's end joint, then the rebind that follows.
        long[] fit = new long[Math.min(120, frames)];
        dragJoint(w, fit);
        inter.put("rebind after fitting (background)", timed(view, () -> {
            model.setMode(Mode.POSE);
            model.bindNow();
        }));
        try {
            Path dir = Files.createTempDirectory("posegen-bench");
            Path png = dir.resolve("posed.png");
            inter.put("export PNG (first, creates context)", timed(view, () -> w.commands().export().exportPng(png, ExportOptions.plain())));
            inter.put("export PNG", timed(view, () -> w.commands().export().exportPng(png, ExportOptions.plain())));
            Path project = dir.resolve("bench.posegen");
            inter.put("save project", timed(view, () -> model.loader().saveProject(project)));
            inter.put("open project (+ bind)", timed(view, () -> {
                w.commands().file().openProjectIO(project);
                model.bindNow();
            }));
            Files.deleteIfExists(png);
            Files.deleteIfExists(project);
            Files.deleteIfExists(dir);
        } catch (java.io.IOException e) {
            throw new IllegalStateException(e);
        }
        int vw = call(panel::getWidth), vh = call(panel::getHeight);
        return new Result(character, tris, vw, vh, boneName, times, fit, inter, String.valueOf(org.posegen.render.GlSupport.description()));
    }

    /** Drags a bone around its start with the rotate tool, one paint per step; times each frame into {@code out} if given. */
    private static void drag(SceneView view, int bone, int n, long[] out) {
        JComponent panel = view.component();
        double[] geo = call(() -> {
            float[] s = view.model().display().segments();
            Point a = view.toScreen(s[4 * bone], s[4 * bone + 1]);
            Point b = view.toScreen(s[4 * bone + 2], s[4 * bone + 3]);
            return new double[]{a.x, a.y, b.x, b.y};
        });
        double sx = geo[0], sy = geo[1];
        double r = Math.hypot(geo[2] - sx, geo[3] - sy) * 0.7;
        double a0 = Math.atan2(geo[3] - sy, geo[2] - sx);
        onEdt(() -> panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_PRESSED, sx + r * Math.cos(a0), sy + r * Math.sin(a0))));
        for (int k = 0; k < n; k++) {
            // Sweep 100 degrees back and forth.
            double phase = (k % 80) / 80.0;
            double a = a0 - Math.toRadians(100) * (phase < 0.5 ? 2 * phase : 2 - 2 * phase) - Math.toRadians(5);
            double x = sx + r * Math.cos(a), y = sy + r * Math.sin(a);
            int kk = k;
            onEdt(() -> {
                long t0 = System.nanoTime();
                panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_DRAGGED, x, y));
                panel.paintImmediately(0, 0, panel.getWidth(), panel.getHeight());
                if (out != null) {
                    out[kk] = System.nanoTime() - t0;
                }
            });
        }
        onEdt(() -> panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_RELEASED, sx + r * Math.cos(a0), sy + r * Math.sin(a0))));
    }

    /** Drags the control point at the end of the left hand with the move tool. */
    private static void dragJoint(EditorWindow w, long[] out) {
        SceneView view = w.view();
        JComponent panel = view.component();
        onEdt(() -> w.commands().setTool(w.commands().moveTool));
        double[] p = call(() -> {
            EditorSession m = view.model();
            int b = m.rig().indexOf("hand_l") >= 0 ? m.rig().indexOf("hand_l") : m.rig().boneCount() - 1;
            int j = m.joints().jointOf(b, true);
            Point s = view.toScreen(m.joints().x(j), m.joints().y(j));
            return new double[]{s.x, s.y};
        });
        onEdt(() -> panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_PRESSED, p[0], p[1])));
        for (int k = 0; k < out.length; k++) {
            double x = p[0] + 30 * Math.sin(k * 0.1), y = p[1] + 20 * Math.sin(k * 0.07);
            int kk = k;
            onEdt(() -> {
                long t0 = System.nanoTime();
                panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_DRAGGED, x, y));
                panel.paintImmediately(0, 0, panel.getWidth(), panel.getHeight());
                out[kk] = System.nanoTime() - t0;
            });
        }
        onEdt(() -> panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_RELEASED, p[0] + 12, p[1] + 6)));
    }

    private static MouseEvent mouse(JComponent c, int id, double x, double y) {
        int mods = id == MouseEvent.MOUSE_RELEASED ? 0 : InputEvent.BUTTON1_DOWN_MASK;
        int button = id == MouseEvent.MOUSE_DRAGGED ? MouseEvent.NOBUTTON : MouseEvent.BUTTON1;
        return new MouseEvent(c, id, System.currentTimeMillis(), mods, (int) Math.round(x), (int) Math.round(y), 1, false, button);
    }

    /** Runs on the event thread, then paints the view at once; returns the milliseconds it all took. */
    private static double timed(SceneView view, Runnable r) {
        double[] ms = new double[1];
        onEdt(() -> {
            long t0 = System.nanoTime();
            r.run();
            JComponent p = view.component();
            p.paintImmediately(0, 0, p.getWidth(), p.getHeight());
            ms[0] = (System.nanoTime() - t0) / 1e6;
        });
        return ms[0];
    }

    private static void waitUntil(java.util.function.BooleanSupplier ready, long millis) {
        long end = System.currentTimeMillis() + millis;
        while (!call(ready::getAsBoolean)) {
            if (System.currentTimeMillis() > end) {
                throw new IllegalStateException("the editor did not become ready within " + millis / 1000 + " s");
            }
            try {
                Thread.sleep(50);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted", e);
            }
        }
    }

    private static void onEdt(Runnable r) {
        EditorApp.onEdt(r);
    }

    private static <T> T call(java.util.function.Supplier<T> s) {
        AtomicReference<T> ref = new AtomicReference<>();
        EditorApp.onEdt(() -> ref.set(s.get()));
        return ref.get();
    }
}
