package org.posegen.editor.ui;

import java.nio.file.Path;

import org.posegen.editor.AnimationExport;
import org.posegen.editor.ExportOptions;
import org.posegen.frames.FrameView;

/**
 * Everything the editor asks the user: file choices, confirmations, messages. The window uses
 * {@link SwingPrompts}; GUI tests substitute scripted answers so they need no file dialogs.
 */
public interface Prompts extends Reporter {
    /** What to do with unsaved changes. */
    enum SaveChoice { SAVE, DISCARD, CANCEL }

    /** A file to read, or null if the user cancelled. */
    Path openFile(String title, FileKind kind);

    /** A file to read, the dialog starting in {@code folder} (null: where it last was), or null if cancelled. */
    default Path openFile(String title, FileKind kind, Path folder) {
        return openFile(title, kind);
    }

    /** A file to write (overwriting confirmed), or null if the user cancelled. */
    Path saveFile(String title, FileKind kind, Path suggestion);

    /**
     * A PNG to export and how, or null if the user cancelled.
     *
     * @param bounds     the bounds to preselect (fit when the posed character leaves the picture)
     * @param pictureSize the output size with picture bounds at scale 1, {w, h}
     * @param fitSize    the output size with fit bounds at scale 1
     */
    PngRequest exportPng(Path suggestion, ExportOptions defaults, FrameView.Bounds bounds, int[] pictureSize, int[] fitSize);

    /**
     * The settings of an animation export, or null if the user cancelled.
     *
     * @param clipSummary what the clip on the timeline is ("walk: 3 keys, 1 s, looping"), or null when it has no keys
     */
    AnimationRequest exportAnimation(AnimationRequest defaults, java.util.List<String> poseChoices, String clipSummary);

    /**
     * The settings of an export for engines, or null if the user cancelled.
     *
     * @param clipChoices the clips offered, by label (see {@code EngineExport.clipChoices})
     */
    EngineRequest exportForEngines(EngineRequest defaults, java.util.List<String> clipChoices);

    /** Asks what to do with unsaved changes before {@code action} ("quitting", "opening another project"). */
    SaveChoice unsavedChanges(String documentName, String action);

    /** A yes/no question; true for yes. */
    boolean confirm(String title, String question);

    /** A line of text, or null if cancelled. */
    String askText(String title, String question, String initial);

    /** An informational message. */
    void inform(String title, String message);

    /**
     * The picture with its flat background removed, previewed with a tolerance the user chooses,
     * or null if the user cancelled. @param name the picture's name, for the dialog
     */
    org.posegen.picture.FlatBackground.Result removeBackground(java.awt.image.BufferedImage picture, String name);

    /** The kinds of files the editor opens and saves. */
    enum FileKind {
        PICTURE("Pictures (PNG, JPEG)", "png", "jpg", "jpeg"),
        PROJECT("Posegen projects", "posegen"),
        RIG("Rig files (JSON)", "json"),
        POSE("Pose files (JSON)", "json"),
        CLIP("Clip files (JSON)", "json"),
        GIF("Animated GIF", "gif"),
        PNG("PNG pictures", "png"),
        FOLDER("Folders");

        final String description;
        final String[] extensions;

        FileKind(String description, String... extensions) {
            this.description = description;
            this.extensions = extensions;
        }
    }

    /** A PNG export: where, with what, bounded by the picture or fit around the character. */
    record PngRequest(Path file, ExportOptions options, FrameView.Bounds bounds) {
        public PngRequest(Path file, ExportOptions options) {
            this(file, options, FrameView.Bounds.PICTURE);
        }
    }

    /**
     * An export for engines: the format, the clips chosen (labels out of the choices offered; none:
     * the current pose only), the main output file, and the bone influences kept per vertex.
     */
    record EngineRequest(org.posegen.export.ExportFormat format, java.util.List<String> clips, Path out, int maxInfluences) {
        public EngineRequest {
            clips = java.util.List.copyOf(clips);
        }
    }

    /**
     * An animation export: the clip on the timeline ({@code clip}) or the in-between of {@code
     * frames} frames from a start to a target pose (names out of the choices offered); written as
     * {@code format} to {@code out} (the folder for PNG frames, else the .gif or .png file) with the
     * file prefix; bounded by the picture or fit; what the frames show.
     */
    record AnimationRequest(Path out, String prefix, int frames, String startPose, String targetPose,
                            ExportOptions options, boolean clip, AnimationExport.Format format, FrameView.Bounds bounds) {
        /** PNG frames of an in-between, bounded by the picture. */
        public AnimationRequest(Path folder, String prefix, int frames, String startPose, String targetPose, ExportOptions options) {
            this(folder, prefix, frames, startPose, targetPose, options, false, AnimationExport.Format.FRAMES,
                    FrameView.Bounds.PICTURE);
        }

        /** The folder of PNG frames (the output, for the other formats). */
        public Path folder() {
            return out;
        }
    }
}
