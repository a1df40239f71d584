package org.posegen.editor.ui;

import java.nio.file.Path;

import org.posegen.editor.ExportOptions;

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

    /** A PNG to export and how, or null if the user cancelled. */
    PngRequest exportPng(Path suggestion, ExportOptions defaults, int pictureWidth, int pictureHeight);

    /** The settings of an animation export, or null if the user cancelled. */
    AnimationRequest exportAnimation(AnimationRequest defaults, java.util.List<String> poseChoices);

    /** Asks what to do with unsaved changes before {@code action} ("quitting", "opening another project"). */
    SaveChoice unsavedChanges(String documentName, String action);

    /** A yes/no question; true for yes. */
    boolean confirm(String title, String question);

    /** A line of text, or null if cancelled. */
    String askText(String title, String question, String initial);

    /** An informational message. */
    void inform(String title, String message);

    /** The kinds of files the editor opens and saves. */
    enum FileKind {
        PICTURE("Pictures (PNG, JPEG)", "png", "jpg", "jpeg"),
        PROJECT("Posegen projects", "posegen"),
        RIG("Rig files (JSON)", "json"),
        POSE("Pose files (JSON)", "json"),
        PNG("PNG pictures", "png"),
        FOLDER("Folders");

        final String description;
        final String[] extensions;

        FileKind(String description, String... extensions) {
            this.description = description;
            this.extensions = extensions;
        }
    }

    /** A PNG export: where and with what. */
    record PngRequest(Path file, ExportOptions options) {
    }

    /**
     * An animation export: folder, file prefix, number of frames, start and target pose (names out
     * of the choices offered), and what the frames show.
     */
    record AnimationRequest(Path folder, String prefix, int frames, String startPose, String targetPose,
                            ExportOptions options) {
    }
}
