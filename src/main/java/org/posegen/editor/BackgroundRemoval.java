package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.nio.file.Path;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.edit.ImportPictureEdit;
import org.posegen.io.AtomicFiles;
import org.posegen.io.InputException;
import org.posegen.mesh.CanvasMesh;
import org.posegen.picture.FlatBackground;
import org.posegen.skeleton.SkeletonEdits;

/**
 * A flat background made transparent in the editor, for a picture without transparency (a
 * JPEG), whose character the fit cannot otherwise find: the result ({@link FlatBackground}) is
 * saved as a PNG beside the picture ({@code NAME-transparent.png}, atomically: a project then
 * refers to it) and put in place of the picture with the biped fitted to it, as one edit, "Remove
 * background"; undo brings back the picture with its background and the rig before. On the
 * editor's thread.
 */
public final class BackgroundRemoval {
    private BackgroundRemoval() {
    }

    /** Whether the picture would need it: not one pixel is transparent. */
    public static boolean needed(BufferedImage picture) {
        return !FlatBackground.hasTransparency(picture);
    }

    /**
     * Where the picture without its background is saved: beside {@code picture}, as
     * {@code NAME-transparent.png} (never the picture itself: its name gains "-transparent").
     */
    public static Path fileFor(Path picture) {
        Path abs = picture.toAbsolutePath();
        return abs.resolveSibling(abs.getFileName().toString().replaceFirst("\\.[^.]*$", "") + "-transparent.png");
    }

    /**
     * Saves {@code removed} (the session's picture with its background removed) beside the picture
     * and puts it in, with the rig fitted to it, as one edit.
     *
     * @return the fit (or the placement when the fit fails), whose notice the session shows
     * @throws InputException when the new picture cannot be written or meshed (nothing changes)
     * @throws IllegalStateException when the picture did not come from a file
     */
    public static AutoFit.Outcome apply(EditorSession session, FlatBackground.Result removed) {
        Document doc = session.document();
        if (doc.picturePath() == null) {
            throw new IllegalStateException("the picture did not come from a file, so there is nowhere to save it without its background");
        }
        BufferedImage picture = removed.picture();
        double[] box = PictureBounds.opaqueBox(picture);
        if (box == null) {
            throw new IllegalArgumentException("the whole picture is within the tolerance of the background colour: lower the tolerance");
        }
        Path file = fileFor(doc.picturePath());
        CanvasMesh mesh;
        try {
            mesh = doc.settings().canvasFor(picture);
        } catch (IllegalArgumentException e) {
            throw new InputException(file, e.getMessage(), e);
        }
        AutoFit.Outcome fit = AutoFit.orPlaced(picture, doc.rig(),
                SkeletonEdits.placeOver(doc.rig(), DocumentLoader.opaqueOrFull(doc.picture()), box));
        AtomicFiles.writePng(file, picture);
        DocumentState after = new DocumentState(picture, file, mesh, fit.rig(), doc.settings(), doc.pose());
        session.batch(() -> {
            session.gestures().cancelGesture();
            session.endPreview();
            session.loader().showFit(fit);
            session.perform(ImportPictureEdit.changed(doc, "Remove background", after, session.mode()));
        });
        return fit;
    }
}
