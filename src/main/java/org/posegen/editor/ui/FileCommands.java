package org.posegen.editor.ui;

import java.nio.file.Path;

import org.posegen.editor.AutoFit;
import org.posegen.editor.BackgroundRemoval;
import org.posegen.editor.DocumentLoader;
import org.posegen.editor.EditorSession;
import org.posegen.editor.RecentFolders;
import org.posegen.io.InputException;
import org.posegen.io.ProjectIO;
import org.posegen.io.RigIO;
import org.posegen.picture.FlatBackground;
import org.posegen.skeleton.SkeletonData;

/**
 * The File menu's commands: import a picture, open and save projects, load and save rigs, and
 * the question about unsaved changes before the document is replaced. Runs on the event thread;
 * failures propagate to the calling {@link EditorAction}, which reports them.
 */
final class FileCommands {
    /** What to do after a picture is opened; the binding follows every fitting drag by itself. */
    static final String FIT_HINT = "drag the control points onto the joints; the binding follows automatically;"
            + " then pick a pose or rotate bones";

    private final Commands c;

    FileCommands(Commands c) {
        this.c = c;
    }

    private EditorSession model() {
        return c.model();
    }

    void importPicture() {
        Path f = c.prompts().openFile("Import picture", Prompts.FileKind.PICTURE, c.openFolder(RecentFolders.Kind.PICTURE));
        if (f != null) {
            importPicture(f);
        }
    }

    void importPicture(Path f) {
        c.view().cancelGesture();
        AutoFit.Outcome fit = model().loader().importPicture(f);
        c.folders().used(RecentFolders.Kind.PICTURE, f);
        c.setTool(c.moveTool);
        c.status("Imported " + f.getFileName() + " (" + model().picture().getWidth() + "x" + model().picture().getHeight()
                + "): " + FIT_HINT);
        if (!offerBackgroundRemoval("Import picture") && !fit.fitted()) {
            c.prompts().inform("Import picture", fit.notice() + ".");
        }
    }

    /**
     * For a picture without transparency: says so and offers to remove its flat background.
     *
     * @return whether the picture had no transparency (the offer was made)
     */
    boolean offerBackgroundRemoval(String title) {
        if (!BackgroundRemoval.needed(model().picture())) {
            return false;
        }
        Path p = model().document().picturePath();
        if (c.prompts().confirm(title, (p == null ? "The picture" : p.getFileName()) + " has no transparent background, so "
                + "the skeleton cannot tell the character from it and is placed over the whole picture.\nRemove a flat "
                + "background (make the colour around the character transparent)?")) {
            removeBackground();
        }
        return true;
    }

    /** Previews the picture with its flat background removed and, when accepted, puts it in (one undo step). */
    void removeBackground() {
        String name = model().document().picturePath() == null ? "the picture" : model().document().picturePath().getFileName().toString();
        FlatBackground.Result r = c.prompts().removeBackground(model().picture(), name);
        if (r != null) {
            c.view().cancelGesture();
            BackgroundRemoval.apply(model(), r);
            c.setTool(c.moveTool);
            c.status("Background removed (" + r.removed() + " pixels made transparent); saved as "
                    + model().document().picturePath().getFileName());
        }
    }

    void openProject() {
        if (!confirmDiscard("opening another project")) {
            return;
        }
        Path f = c.prompts().openFile("Open project", Prompts.FileKind.PROJECT, c.openFolder(RecentFolders.Kind.PROJECT));
        if (f != null) {
            openProjectIO(f);
        }
    }

    /**
     * Opens a project without asking about unsaved changes (the caller has). When its picture is
     * missing or unreadable, offers to locate it (and again while the one chosen cannot be read)
     * and keeps the rest of the project; declined, the open document stays as it was.
     */
    void openProjectIO(Path f) {
        c.view().cancelGesture();
        Path picture = null;
        String notice;
        while (true) {
            try {
                notice = model().loader().openProject(f, picture);
                break;
            } catch (InputException e) {
                Path bad = picture != null && picture.equals(e.file()) ? picture : DocumentLoader.unreadablePicture(e);
                if (bad == null) {
                    throw e;
                }
                picture = locatePicture(f, e);
                if (picture == null) {
                    c.status("Did not open " + f.getFileName() + ": its picture " + bad.getFileName() + " cannot be read");
                    return;
                }
            }
        }
        c.folders().used(RecentFolders.Kind.PROJECT, f);
        c.folders().used(RecentFolders.Kind.PICTURE, picture);
        c.setTool(c.lastRotateTool());
        c.view().fitPicture();
        c.status((picture == null ? "Opened " + f.getFileName()
                : "Opened " + f.getFileName() + " with the picture " + picture.getFileName() + "; save the project to keep it")
                + (notice == null ? "" : ". " + notice));
    }

    /** Asks whether to locate a project's picture, then for the file; null if declined or cancelled. */
    private Path locatePicture(Path project, InputException problem) {
        String q = SwingPrompts.message(problem) + "\n\nLocate the picture? The project's rig, skinning settings, pose"
                + " and painted weights are kept.";
        if (!c.prompts().confirm("Picture not found", q)) {
            return null;
        }
        Path folder = project.toAbsolutePath().getParent();
        return c.prompts().openFile("Locate the picture of " + project.getFileName(), Prompts.FileKind.PICTURE, folder);
    }

    /** Saves to the project file, asking for one if there is none. @return whether it was saved */
    boolean saveProject() {
        if (model().projectFile() == null) {
            return saveProjectAs();
        }
        model().loader().saveProject(model().projectFile());
        c.status("Saved " + model().projectFile().getFileName());
        return true;
    }

    boolean saveProjectAs() {
        String name = model().projectFile() != null ? model().projectFile().getFileName().toString()
                : c.baseName() + "." + ProjectIO.EXTENSION;
        Path suggestion = c.saveFolder(RecentFolders.Kind.PROJECT).resolve(name);
        Path f = c.prompts().saveFile("Save project as", Prompts.FileKind.PROJECT, suggestion);
        if (f == null) {
            return false;
        }
        model().loader().saveProject(f);
        c.folders().used(RecentFolders.Kind.PROJECT, f);
        c.status("Saved " + f.getFileName());
        return true;
    }

    /**
     * Asks about unsaved changes before {@code action}.
     *
     * @return true if the caller may go on (saved, discarded, or nothing to save)
     */
    boolean confirmDiscard(String action) {
        if (!model().isDirty()) {
            return true;
        }
        return switch (c.prompts().unsavedChanges(documentName(), action)) {
            case SAVE -> saveProject();
            case DISCARD -> true;
            case CANCEL -> false;
        };
    }

    /** The project's file name, or "Untitled". */
    String documentName() {
        return model().projectFile() == null ? "Untitled" : model().projectFile().getFileName().toString();
    }

    void loadRig() {
        Path f = c.prompts().openFile("Load rig", Prompts.FileKind.RIG, c.openFolder(RecentFolders.Kind.RIG));
        if (f == null) {
            return;
        }
        SkeletonData rig = RigIO.read(f);
        c.folders().used(RecentFolders.Kind.RIG, f);
        model().rigOperations().replaceRig(rig, "Load rig " + f.getFileName());
        c.setTool(c.moveTool);
        c.status("Loaded rig " + rig.name() + " (" + rig.boneCount() + " bones) from " + f.getFileName());
    }

    void saveRig() {
        Path suggestion = c.saveFolder(RecentFolders.Kind.RIG).resolve(c.baseName() + ".rig.json");
        Path f = c.prompts().saveFile("Save rig", Prompts.FileKind.RIG, suggestion);
        if (f != null) {
            RigIO.write(f, model().rig());
            c.folders().used(RecentFolders.Kind.RIG, f);
            c.status("Saved rig to " + f.getFileName());
        }
    }

    /** Closes the window unless the user cancels at the question about unsaved changes. */
    void quit() {
        if (confirmDiscard("quitting") && c.window() != null) {
            c.window().dispose();
        }
    }
}
