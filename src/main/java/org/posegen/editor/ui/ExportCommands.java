package org.posegen.editor.ui;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.posegen.editor.ExportOptions;
import org.posegen.editor.Exports;
import org.posegen.editor.PoseLibrary;
import org.posegen.editor.RecentFolders;
import org.posegen.io.PoseIO;
import org.posegen.render.OffscreenRenderer;
import org.posegen.skeleton.LocalPose;

/**
 * The Export menu's commands: the posed picture as a PNG, an animation as PNG frames behind an
 * {@link ExportProgressDialog}. Owns the offscreen renderer (made on first use, closed with the
 * window). Runs on the event thread.
 */
final class ExportCommands {
    /** Choice names for the animation dialog's pose lists. */
    static final String CURRENT_POSE = "Current pose";
    static final String REST_POSE = "Rest pose";

    private final Commands c;
    private OffscreenRenderer offscreen;

    ExportCommands(Commands c) {
        this.c = c;
    }

    OffscreenRenderer offscreen() {
        if (offscreen == null) {
            offscreen = new OffscreenRenderer();
        }
        return offscreen;
    }

    void exportPng() {
        Path suggestion = c.folderFor(RecentFolders.Kind.EXPORT).resolve(c.baseName() + "_posed.png");
        ExportOptions defaults = new ExportOptions(1, false, false);
        Prompts.PngRequest r = c.prompts().exportPng(suggestion, defaults, c.model().picture().getWidth(), c.model().picture().getHeight());
        if (r == null) {
            return;
        }
        exportPng(r.file(), r.options());
    }

    void exportPng(Path file, ExportOptions o) {
        BufferedImage img = Exports.renderCurrent(c.model(), offscreen(), o);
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
        // The folder of the last PNG or animation export, else a new frames folder in the project's or home folder.
        Path folder = c.folders().last(RecentFolders.Kind.EXPORT);
        if (folder == null) {
            folder = c.folderFor(RecentFolders.Kind.EXPORT).resolve(c.baseName() + "_frames");
        }
        String target = c.pose().poses().isEmpty() ? REST_POSE : c.pose().poses().get(c.pose().poses().size() > 4 ? 4 : 0).label();
        Prompts.AnimationRequest d = new Prompts.AnimationRequest(folder, "frame", 24, CURRENT_POSE, target,
                new ExportOptions(1, false, false));
        Prompts.AnimationRequest r = c.prompts().exportAnimation(d, animationPoseChoices());
        if (r == null) {
            return;
        }
        c.folders().usedFolder(RecentFolders.Kind.EXPORT, r.folder());
        Exports.Animation job = new Exports.Animation(c.model(), rotationsOf(r.startPose()), rotationsOf(r.targetPose()),
                r.frames(), r.folder(), r.prefix(), r.options());
        if (job.wouldOverwrite() && !c.prompts().confirm("Export animation",
                "Frames named " + r.prefix() + "_….png already exist in " + r.folder() + ". Replace them?")) {
            return;
        }
        runAnimation(job, r.folder());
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
    private void runAnimation(Exports.Animation job, Path folder) {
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
