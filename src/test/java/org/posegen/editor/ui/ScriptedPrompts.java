package org.posegen.editor.ui;

import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

import org.posegen.editor.ExportOptions;
import org.posegen.frames.FrameView;

/** Prompts answered by the test: each question takes the next queued answer; failures are recorded. */
final class ScriptedPrompts implements Prompts {
    final Deque<Object> answers = new ArrayDeque<>();
    final List<String> failures = new ArrayList<>();
    final List<String> messages = new ArrayList<>();
    /** Where each file question started: the open dialog's folder, the suggested file, the animation's folder. */
    final List<Path> offered = new ArrayList<>();
    /** The bounds each export dialog preselected. */
    final List<FrameView.Bounds> offeredBounds = new ArrayList<>();

    /** Forgets what earlier tests queued and recorded. */
    void reset() {
        answers.clear();
        failures.clear();
        messages.clear();
        offered.clear();
        offeredBounds.clear();
    }

    ScriptedPrompts answer(Object a) {
        answers.add(a);
        return this;
    }

    private Object next(String question) {
        if (answers.isEmpty()) {
            throw new AssertionError("the editor asked '" + question + "' but the test queued no answer");
        }
        Object a = answers.poll();
        return a == NONE ? null : a;
    }

    /** Queue this to answer a question with null (the user cancelled). */
    static final Object NONE = new Object();

    @Override
    public void failed(String what, Throwable error) {
        failures.add(what + ": " + SwingPrompts.message(error));
        if (!(error instanceof org.posegen.io.InputException)) {
            error.printStackTrace(); // unexpected: show where
        }
    }

    @Override
    public Path openFile(String title, FileKind kind) {
        return (Path) next(title);
    }

    @Override
    public Path openFile(String title, FileKind kind, Path folder) {
        offered.add(folder);
        return (Path) next(title);
    }

    @Override
    public Path saveFile(String title, FileKind kind, Path suggestion) {
        offered.add(suggestion);
        return (Path) next(title);
    }

    @Override
    public PngRequest exportPng(Path suggestion, ExportOptions defaults, FrameView.Bounds bounds, int[] pictureSize, int[] fitSize) {
        offered.add(suggestion);
        offeredBounds.add(bounds);
        return (PngRequest) next("export PNG");
    }

    @Override
    public AnimationRequest exportAnimation(AnimationRequest defaults, List<String> poseChoices, String clipSummary) {
        offered.add(defaults.folder());
        offeredBounds.add(defaults.bounds());
        return (AnimationRequest) next("export animation " + poseChoices);
    }

    /** The clips the last export for engines offered. */
    List<String> engineClips = List.of();

    @Override
    public EngineRequest exportForEngines(EngineRequest defaults, List<String> clipChoices) {
        offered.add(defaults.out());
        engineClips = List.copyOf(clipChoices);
        return (EngineRequest) next("export for engines " + clipChoices);
    }

    @Override
    public SaveChoice unsavedChanges(String documentName, String action) {
        return (SaveChoice) next("unsaved changes before " + action);
    }

    @Override
    public boolean confirm(String title, String question) {
        return (Boolean) next(question);
    }

    @Override
    public String askText(String title, String question, String initial) {
        return (String) next(question);
    }

    @Override
    public void inform(String title, String message) {
        messages.add(title + ": " + message);
    }

    /** Answered with a queued tolerance (Integer): the removal at that tolerance; or NONE (cancelled). */
    @Override
    public org.posegen.picture.FlatBackground.Result removeBackground(java.awt.image.BufferedImage picture, String name) {
        Integer tolerance = (Integer) next("remove the background of " + name);
        return tolerance == null ? null : org.posegen.picture.FlatBackground.remove(picture, tolerance);
    }
}
