package org.posegen.editor.ui;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.posegen.editor.EditorSession;
import org.posegen.editor.PoseLibrary;
import org.posegen.editor.document.Mode;
import org.posegen.io.Home;
import org.posegen.io.InputException;
import org.posegen.io.PoseIO;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Pose;

/**
 * The Pose menu's commands: stored poses (the library of the installation's and the user's pose
 * folders), the rest pose, saving the current pose, and turning the selected bone. Loading a pose
 * animates the skeleton into it with the {@link PoseAnimator}. Runs on the event thread.
 */
final class PoseCommands {
    private final Commands c;
    private final PoseAnimator animator;
    private final List<Runnable> libraryListeners = new ArrayList<>();
    private List<PoseLibrary.Entry> poses = List.of();

    PoseCommands(Commands c) {
        this.c = c;
        this.animator = new PoseAnimator(c.model());
        refreshLibrary();
    }

    private EditorSession model() {
        return c.model();
    }

    /** Eases the skeleton from one pose into another after a pose is loaded. */
    PoseAnimator animator() {
        return animator;
    }

    /** Turns the selected bone by {@code degrees} (counter-clockwise positive) as one undo step. */
    void rotateSelected(double degrees) {
        int b = model().selectedBone();
        if (b < 0) {
            c.status("Select a bone first: click it, or pick it in the list on the right");
            return;
        }
        model().posing().rotateBone(b, Math.toRadians(degrees), true);
        c.followMode();
    }

    /** Sets a bone's angle relative to its rest direction, in degrees. */
    void setAngle(int bone, double degrees) {
        model().posing().setBoneAngle(bone, Math.toRadians(degrees));
        c.followMode();
    }

    /** The stored poses, installation's first, then the user's. */
    List<PoseLibrary.Entry> poses() {
        return poses;
    }

    void addLibraryListener(Runnable r) {
        libraryListeners.add(r);
    }

    /** Reads the pose folders again and tells the listeners (the pose buttons and menu). */
    void refreshLibrary() {
        poses = PoseLibrary.list(Home.storedPoses(), Home.userPoses());
        libraryListeners.forEach(Runnable::run);
    }

    /** Loads a stored pose, animating the skeleton into it. */
    void loadPose(PoseLibrary.Entry e) {
        Pose p = PoseIO.read(e.file());
        Pose fitting = p.restrictedTo(model().rig());
        if (fitting.anglesDegrees().isEmpty() && fitting.targets().isEmpty() && !p.unknownBones(model().rig()).isEmpty()) {
            throw new InputException(e.file(), "names no bone of this skeleton (only " + Pose.listed(p.unknownBones(model().rig()))
                    + "); nothing to apply");
        }
        LocalPose from = currentOrRest();
        java.util.List<String> missing = model().posing().loadPose(p); // the notice names bones the rig lacks
        c.followMode();
        animator.animate(from, model().pose());
        if (missing.isEmpty()) {
            c.status("Pose " + p.name());
        }
    }

    /** Mirrors the pose shown (left and right swapped) as one undo step. */
    void mirrorPose() {
        model().posing().mirrorPose();
        c.followMode();
        c.status("Mirrored the pose");
    }

    void resetPose() {
        LocalPose from = currentOrRest();
        if (model().mode() == Mode.FIT) {
            model().setMode(Mode.POSE);
        }
        model().posing().resetPose();
        c.followMode();
        animator.animate(from, model().pose());
    }

    /** What the view shows now: the rest pose while fitting, else the current pose. */
    private LocalPose currentOrRest() {
        return model().mode() == Mode.FIT ? LocalPose.rest(model().rig()) : model().pose();
    }

    void savePose() {
        Path folder = Home.userPoses();
        try {
            Files.createDirectories(folder);
        } catch (java.io.IOException e) {
            throw new InputException(folder, "cannot create the pose folder (" + e.getMessage() + ")", e);
        }
        Path f = c.prompts().saveFile("Save pose", Prompts.FileKind.POSE, folder.resolve("my-pose.json"));
        if (f == null) {
            return;
        }
        String name = f.getFileName().toString().replaceFirst("\\.json$", "");
        PoseIO.write(f, model().pose().toPose(name, model().rig()));
        refreshLibrary();
        c.status("Saved pose " + name + " to " + f);
    }
}
