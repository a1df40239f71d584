package org.posegen.editor.ui;

import java.awt.Graphics2D;
import java.awt.GraphicsEnvironment;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicReference;

import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;

import com.formdev.flatlaf.FlatDarkLaf;
import org.posegen.editor.document.WeightKey;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.DocumentLoader;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.editor.PictureBounds;
import org.posegen.io.ProjectIO;
import org.posegen.io.Home;
import org.posegen.io.InputException;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.GlSupport;
import org.posegen.skinning.BindSettings;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.SkeletonData;

/**
 * Starts the editor: look and feel, the uncaught-exception handler, the first document (the default
 * character bound and ready to pose, a picture with the biped placed over it and ready to fit, or
 * a project), the window; then waits until the window is closed.
 */
public final class EditorApp {
    /**
     * How to start.
     *
     * @param file       a picture or a {@code .posegen} project to open, or null for the default character
     * @param benchFrames when positive: drag a bone programmatically for that many frames, print the
     *                   frame times, and close
     * @param dense      use a 640x480 canvas of 153,600 triangles (the thesis's large case)
     */
    public record Options(Path file, int benchFrames, boolean dense) {
        public static Options interactive(Path file) {
            return new Options(file, 0, false);
        }
    }

    private EditorApp() {
    }

    /**
     * Opens the editor and returns when its window has been closed.
     *
     * A bad picture or project file opens the default character and a dialog about the file.
     *
     * @throws IllegalStateException when there is no display or no usable OpenGL
     */
    public static void launch(Options o) {
        if (GraphicsEnvironment.isHeadless()) {
            throw new IllegalStateException("the editor needs a display; on a machine without one run it under xvfb-run,"
                    + " or use the render and animate commands");
        }
        if (!GlSupport.isAvailable()) {
            throw new IllegalStateException("the editor needs OpenGL " + GlSupport.MIN_MAJOR + "." + GlSupport.MIN_MINOR
                    + ": " + GlSupport.unavailableReason());
        }
        installUncaughtHandler();
        CountDownLatch closed = new CountDownLatch(1);
        AtomicReference<EditorWindow> window = new AtomicReference<>();
        AtomicReference<RuntimeException> failure = new AtomicReference<>();
        onEdt(() -> {
            FlatDarkLaf.setup();
            try {
                Started s = open(o);
                EditorWindow w = s.window();
                w.setOnClosed(closed::countDown);
                w.setVisible(true);
                window.set(w);
                if (s.afterShown() != null) {
                    SwingUtilities.invokeLater(s.afterShown());
                }
            } catch (RuntimeException e) {
                failure.set(e);
                closed.countDown();
            }
        });
        if (failure.get() != null) {
            throw failure.get();
        }
        if (o.benchFrames() > 0) {
            EditorBenchmark.Result r = EditorBenchmark.run(window.get(), o.benchFrames());
            System.out.println(r.report());
            System.out.println(PlaybackBenchmark.run(window.get(), o.benchFrames()).report());
            onEdt(() -> window.get().dispose());
        }
        try {
            closed.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /**
     * A window opened for the options, and what it does once it shows: for a start-up file that
     * could not be opened, the dialog about it (null when there is nothing to do).
     */
    record Started(EditorWindow window, Runnable afterShown) {
    }

    /**
     * Builds the model and window for the options; on the event thread. A bad start-up file opens
     * the default character instead, and the window then names the file and the problem in a dialog
     * (started from a file manager, there is no terminal to read): for a project whose picture is
     * missing it offers to locate the picture (see {@link FileCommands#openProjectIO}).
     */
    static Started open(Options o) {
        EditorSession model;
        if (o.dense()) {
            model = new EditorSession(SwingUtilities::invokeLater, denseDocument(), Mode.POSE);
            model.bindNow();
        } else if (o.file() == null) {
            model = defaultSession();
        } else {
            try {
                model = openFile(o.file());
            } catch (InputException e) {
                System.err.println("posegen: " + e.getMessage());
                EditorWindow w = new EditorWindow(defaultSession());
                return new Started(w, () -> reportStartupFile(w, o.file(), e));
            }
        }
        EditorWindow w = new EditorWindow(model);
        String notice = model.takeNotice();
        if (notice != null) {
            w.showStatus(notice);
        }
        // started on a picture: one without transparency gets the offer to remove its background once the window shows
        return new Started(w, model.mode() == Mode.FIT ? () -> w.commands().file().offerBackgroundRemoval("Open picture") : null);
    }

    private static EditorSession defaultSession() {
        EditorSession model = new EditorSession(SwingUtilities::invokeLater, defaultDocument(), Mode.POSE);
        model.bindNow();
        return model;
    }

    /** A session on a picture (fit mode) or a project (pose mode). @throws InputException for a bad file */
    private static EditorSession openFile(Path file) {
        if (!isProject(file)) {
            DocumentLoader.Started start = pictureDocument(file);
            EditorSession model = new EditorSession(SwingUtilities::invokeLater, start.state(), Mode.FIT);
            model.loader().showFit(start.fit());
            return model;
        }
        EditorSession model = new EditorSession(SwingUtilities::invokeLater, defaultDocument(), Mode.POSE);
        try {
            model.loader().openProject(file);
            model.bindNow();
            return model;
        } catch (RuntimeException e) {
            model.close();
            throw e;
        }
    }

    private static boolean isProject(Path file) {
        Path n = file.getFileName();
        return n != null && n.toString().toLowerCase(Locale.ROOT).endsWith("." + ProjectIO.EXTENSION);
    }

    /**
     * Once the window shows the default character in place of a bad start-up file: a project whose
     * picture is missing is opened again with the offer to locate it; any other problem is shown.
     */
    static void reportStartupFile(EditorWindow w, Path file, InputException e) {
        Commands c = w.commands();
        String name = file.getFileName() == null || file.getFileName().toString().isBlank() ? "file"
                : file.getFileName().toString();
        new EditorAction("Open " + name, null, null, null, c.prompts(), () -> {
            if (isProject(file) && DocumentLoader.unreadablePicture(e) != null) {
                c.file().openProjectIO(file);
            } else {
                throw e;
            }
        }).perform();
    }

    /** The default character and its fitted rig, from the installation's assets. */
    public static DocumentState defaultDocument() {
        Path pic = Home.defaultPicture();
        BufferedImage img = PictureIO.read(pic);
        SkeletonData rig = RigIO.read(Home.defaultRig());
        BindSettings s = BindSettings.defaults();
        return new DocumentState(img, pic.toAbsolutePath(), mesh(pic, img, s), rig, s, LocalPose.rest(rig));
    }

    /**
     * A picture with the default biped fitted to it, or, when the fit fails, placed over its opaque
     * area (the rig, fitted to the default picture's opaque box, scaled and moved onto the picture's).
     */
    public static DocumentLoader.Started pictureDocument(Path file) {
        SkeletonData template = RigIO.read(Home.defaultRig());
        double[] fitted = PictureBounds.opaqueBox(PictureIO.read(Home.defaultPicture()));
        return DocumentLoader.pictureDocument(file, template, fitted, BindSettings.defaults());
    }

    /**
     * The thesis's large canvas: the default character letterboxed into 640x480, meshed without
     * trimming in 2-pixel squares, 320 x 240 squares = 153,600 triangles.
     */
    public static DocumentState denseDocument() {
        BufferedImage src = PictureIO.read(Home.defaultPicture());
        SkeletonData rig = RigIO.read(Home.defaultRig());
        int w = 640, h = 480;
        double s = Math.min((double) w / src.getWidth(), (double) h / src.getHeight());
        int sw = (int) Math.round(src.getWidth() * s), sh = (int) Math.round(src.getHeight() * s);
        int ox = (w - sw) / 2, oy = (h - sh) / 2;
        BufferedImage pic = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = pic.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(src, ox, oy, sw, sh, null);
        g.dispose();
        List<BoneData> bones = new ArrayList<>();
        for (BoneData b : rig.bones()) {
            bones.add(b.withPositions(ox + s * b.startX(), oy + s * b.startY(), ox + s * b.endX(), oy + s * b.endY()));
        }
        SkeletonData fitted = rig.withBones(bones);
        BindSettings settings = new BindSettings(BindSettings.defaults().method(), Double.NaN, 2, false);
        CanvasMesh m = settings.canvasFor(pic);
        Path file;
        try { // a project saved from it must refer to this very picture
            file = java.nio.file.Files.createTempFile("posegen-dense-", ".png");
            file.toFile().deleteOnExit();
            org.posegen.io.AtomicFiles.writePng(file, pic);
        } catch (java.io.IOException e) {
            throw new IllegalStateException("cannot write the dense test picture: " + e.getMessage(), e);
        }
        return new DocumentState(pic, file, m, fitted, settings, LocalPose.rest(fitted));
    }

    private static CanvasMesh mesh(Path file, BufferedImage img, BindSettings s) {
        try {
            return s.canvasFor(img);
        } catch (IllegalArgumentException e) {
            throw new InputException(file, e.getMessage(), e);
        }
    }

    /** Reports exceptions no action caught: a dialog for the user, the trace on stderr for a bug report. */
    static void installUncaughtHandler() {
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> {
            System.err.println("posegen: unexpected error on thread " + t.getName() + ":");
            e.printStackTrace();
            if (!GraphicsEnvironment.isHeadless()) {
                SwingUtilities.invokeLater(() -> JOptionPane.showMessageDialog(null,
                        "Something went wrong: " + SwingPrompts.message(e)
                                + "\nThe editor keeps running; if this happens again, please report it.",
                        "Unexpected error", JOptionPane.ERROR_MESSAGE));
            }
        });
    }

    /** Runs on the event thread and waits; rethrows what it threw. */
    static void onEdt(Runnable r) {
        if (SwingUtilities.isEventDispatchThread()) {
            r.run();
            return;
        }
        try {
            SwingUtilities.invokeAndWait(r);
        } catch (InvocationTargetException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException re) {
                throw re;
            }
            if (c instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException(c);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }
}
