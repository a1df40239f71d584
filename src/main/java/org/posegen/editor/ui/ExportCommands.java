package org.posegen.editor.ui;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.posegen.animation.Timeline;
import org.posegen.editor.AnimationExport;
import org.posegen.editor.ExportOptions;
import org.posegen.editor.Exports;
import org.posegen.editor.PoseLibrary;
import org.posegen.editor.RecentFolders;
import org.posegen.frames.FrameView;
import org.posegen.io.PoseIO;
import org.posegen.render.OffscreenRenderer;
import org.posegen.skeleton.LocalPose;

/**
 * The Export menu's commands: the posed picture as a PNG (bounded by the picture, or fit around the
 * character: preselected when the character leaves the picture), an animation (the clip on the
 * timeline or an in-between of two poses) as PNG frames, a GIF or a sprite sheet behind an
 * {@link ExportProgressDialog}. Owns the offscreen renderer (made on first use, closed with the
 * window). Runs on the event thread.
 */
final class ExportCommands {
    /** Choice names for the animation dialog's pose lists. */
    static final String CURRENT_POSE = "Current pose";
    static final String REST_POSE = "Rest pose";

    private final Commands c;
    private final EngineExportCommand engines;
    private OffscreenRenderer offscreen;

    ExportCommands(Commands c) {
        this.c = c;
        this.engines = new EngineExportCommand(c);
    }

    /** File ▸ Export for Engines (see {@link EngineExportCommand}). */
    void exportForEngines() {
        engines.run();
    }

    OffscreenRenderer offscreen() {
        if (offscreen == null) {
            offscreen = new OffscreenRenderer();
        }
        return offscreen;
    }

    void exportPng() {
        c.pose().animator().stop(); // export the pose itself, not a moment of the tween into it
        Path suggestion = c.saveFolder(RecentFolders.Kind.EXPORT).resolve(c.baseName() + "_posed.png");
        ExportOptions defaults = new ExportOptions(1, false, false);
        int[] picture = {c.model().picture().getWidth(), c.model().picture().getHeight()};
        FrameView fit = Exports.view(c.model(), FrameView.Bounds.FIT);
        FrameView.Bounds bounds = Exports.leavesPicture(c.model()) ? FrameView.Bounds.FIT : FrameView.Bounds.PICTURE;
        Prompts.PngRequest r = c.prompts().exportPng(suggestion, defaults, bounds, picture, fit.outputSize(1));
        if (r == null) {
            return;
        }
        exportPng(r.file(), r.options(), r.bounds());
    }

    void exportPng(Path file, ExportOptions o) {
        exportPng(file, o, FrameView.Bounds.PICTURE);
    }

    void exportPng(Path file, ExportOptions o, FrameView.Bounds bounds) {
        BufferedImage img = Exports.renderCurrent(c.model(), offscreen(), o, bounds);
        org.posegen.io.AtomicFiles.writePng(file, img);
        c.folders().used(RecentFolders.Kind.EXPORT, file);
        c.status("Exported " + file.getFileName() + " (" + img.getWidth() + "x" + img.getHeight() + ")");
    }

    /** The names offered as start and target of an animation. */
    List<String> animationPoseChoices() {
        List<String> r = new ArrayList<>();
        r.add(CURRENT_POSE);
        r.add(REST_POSE);
        for (PoseLibrary.Entry e : c.pose().poses()) {
            r.add(e.label());
        }
        return r;
    }

    void exportAnimation() {
        c.pose().animator().stop();
        c.timeline().playback().pause();
        Timeline tl = c.model().document().timeline();
        boolean hasClip = tl.keyCount() > 0;
        String prefix = hasClip ? fileSafe(tl.name()) : "frame";
        // The folder of the last PNG or animation export, else a new frames folder in the project's or home folder.
        Path folder = c.folders().last(RecentFolders.Kind.EXPORT);
        Path out = folder != null ? folder : c.saveFolder(RecentFolders.Kind.EXPORT).resolve(c.baseName() + "_frames");
        String target = poses().isEmpty() ? REST_POSE : poses().get(poses().size() > 4 ? 4 : 0).label();
        FrameView.Bounds bounds = FrameView.Bounds.PICTURE;
        if (hasClip) {
            AnimationExport probe = AnimationExport.clip(c.model(), new AnimationExport.Settings(AnimationExport.Format.FRAMES,
                    out, prefix, bounds, FrameView.DEFAULT_PADDING, ExportOptions.plain()));
            bounds = probe.leavesPicture() ? FrameView.Bounds.FIT : FrameView.Bounds.PICTURE;
        }
        Prompts.AnimationRequest d = new Prompts.AnimationRequest(out, prefix, 24, CURRENT_POSE, target,
                ExportOptions.plain(), hasClip, AnimationExport.Format.FRAMES, bounds);
        String summary = hasClip ? tl.name() + ": " + tl.keyCount() + " keys, " + Timeline.seconds(tl.duration()) + " at "
                + Commands.degrees(tl.fps()) + " fps" + (tl.loop() ? ", looping" : "") : null;
        Prompts.AnimationRequest r = c.prompts().exportAnimation(d, animationPoseChoices(), summary);
        if (r == null) {
            return;
        }
        AnimationExport.Settings s = new AnimationExport.Settings(r.format(), r.out(), r.prefix(), r.bounds(),
                FrameView.DEFAULT_PADDING, r.options());
        AnimationExport job = r.clip() ? AnimationExport.clip(c.model(), s)
                : AnimationExport.tween(c.model(), rotationsOf(r.startPose()), rotationsOf(r.targetPose()), r.frames(),
                        hasClip ? tl.fps() : Timeline.DEFAULT_FPS, s);
        if (r.format() == AnimationExport.Format.FRAMES) {
            c.folders().usedFolder(RecentFolders.Kind.EXPORT, r.out());
        } else {
            c.folders().used(RecentFolders.Kind.EXPORT, r.out());
        }
        if (job.wouldOverwrite() && !c.prompts().confirm("Export animation", (r.format() == AnimationExport.Format.FRAMES
                ? "Frames named " + r.prefix() + "_….png already exist in " + r.out() : r.out().getFileName() + " exists")
                + ". Replace " + (r.format() == AnimationExport.Format.FRAMES ? "them" : "it") + "?")) {
            return;
        }
        runAnimation(job, r.out());
    }

    private List<PoseLibrary.Entry> poses() {
        return c.pose().poses();
    }

    private static String fileSafe(String s) {
        String r = s.replaceAll("[^A-Za-z0-9._-]", "_");
        return r.isBlank() ? "frame" : r;
    }

    /** Local rotations for a pose choice of the animation dialog. */
    LocalPose rotationsOf(String choice) {
        if (CURRENT_POSE.equals(choice)) {
            return c.model().pose();
        }
        if (REST_POSE.equals(choice)) {
            return LocalPose.rest(c.model().rig());
        }
        for (PoseLibrary.Entry e : c.pose().poses()) {
            if (e.label().equals(choice)) {
                return PoseIO.readLocal(e.file(), c.model().rig());
            }
        }
        throw new IllegalArgumentException("no pose named '" + choice + "'");
    }

    /** Runs the export on a worker thread behind a modal progress dialog with a cancel button. */
    private void runAnimation(AnimationExport job, Path folder) {
        new ExportProgressDialog(c.window(), job.frames()).run(job, offscreen(), folder, c::status,
                e -> c.prompts().failed("Export animation", e));
    }

    void close() {
        if (offscreen != null) {
            offscreen.close();
            offscreen = null;
        }
    }
}
