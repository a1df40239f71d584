package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;

import org.posegen.animation.Timeline;
import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.document.Mode;
import org.posegen.editor.edit.ImportPictureEdit;
import org.posegen.io.InputException;
import org.posegen.io.PartMapIO;
import org.posegen.io.PictureIO;
import org.posegen.io.PoseIO;
import org.posegen.io.ProjectIO;
import org.posegen.io.WeightsIO;
import org.posegen.mesh.CanvasMesh;
import org.posegen.parts.PartGroups;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartPieces;
import org.posegen.parts.PartSides;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonEdits;
import org.posegen.skeleton.fit.UnsureJoint;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.Weights;

/**
 * A session's document from files and back: a picture imported (as one edit), a project file
 * opened (everything read and checked before anything changes; the history starts afresh) and
 * saved (atomically). Every failure is an {@link InputException} naming the file and the problem,
 * and leaves the session as it was. Reached through {@link EditorSession#loader()}; the static
 * methods do the reading and writing without a session.
 */
public final class DocumentLoader {
    private final EditorSession session;

    DocumentLoader(EditorSession session) {
        this.session = session;
    }

    /**
     * Imports a picture as one edit, fit mode: the biped fitted to it ({@link AutoFit}; the joints
     * it is unsure of drawn in the warning colour), or, when that fails or the rig is not the
     * biped, the skeleton moved onto its opaque area; the notice says which and why.
     */
    public AutoFit.Outcome importPicture(Path file) {
        Imported i = importPicture(session.document(), file, session.mode());
        session.batch(() -> {
            session.gestures().cancelGesture();
            session.endPreview();
            showFit(i.fit());
            session.perform(i.edit());
        });
        return i.fit();
    }

    /** Shows what an automatic fit found: its joints to check drawn in the warning colour from now on, and its notice. */
    public void showFit(AutoFit.Outcome fit) {
        session.display().check(fit.check(), session.rig(), session.joints());
        session.notice(fit.notice());
    }

    /** A picture import: the edit and the fit (or placement) of the rig it holds. */
    public record Imported(ImportPictureEdit edit, AutoFit.Outcome fit) {
    }

    /** A picture to start the editor on, with the biped fitted to it (or placed over it) and what to tell the user. */
    public record Started(DocumentState state, AutoFit.Outcome fit) {
    }

    /**
     * Opens a project file in pose mode, replacing the document and clearing the history; what
     * {@link #openProject(Path, Path)} has to say goes to the status bar.
     */
    public void openProject(Path file) {
        String notice = openProject(file, null);
        if (notice != null) {
            session.notice(notice);
        }
    }

    /**
     * Opens a project file with another picture in place of the one it names (moved or lost): the
     * rest of the project is kept, and the document counts as unsaved until saved with the new
     * picture's path. {@code picture} null: the project's own.
     *
     * @return a notice for the user when something could not be kept (painted weights that do not
     *         fit the new picture), else null
     */
    public String openProject(Path file, Path picture) {
        Opened o = open(file, picture);
        Document doc = session.document();
        session.batch(() -> {
            session.replaceDocument(o.state(), Mode.POSE, file.toAbsolutePath());
            session.follow(doc.change(() -> {
                if (o.painted() != null) {
                    doc.setPainted(doc.weightKey(), o.painted());
                }
                doc.setTimeline(o.clip());
                doc.clearParts();
                doc.setPartsOn(o.parts());
                if (o.partLabels() != null) {
                    doc.setPartLabels(doc.partKey(), o.partLabels());
                }
            }));
            if (picture != null) {
                session.saved(file, false); // the project file still names the old picture
            }
            session.display().check(o.check(), session.rig(), session.joints());
        });
        String check = o.check().notice(session.rig());
        return o.notice() == null ? check : check == null ? o.notice() : o.notice() + ". " + check;
    }

    /** Saves the document as a project file and remembers it as the session's project. */
    public void saveProject(Path file) {
        Document doc = session.document();
        save(doc, file, session.binding().paintedWeights(), doc.partsOn() ? session.parts().mapNow() : null,
                session.display().fitCheck().remaining(doc.rig()));
        session.saved(file, true);
    }

    /**
     * A project read from its file: the document, the painted weights it holds (or null), its clip,
     * whether its body parts are on, its part map's labels (or null for the automatic map), the
     * joints still to check of an automatic fit, and a notice of what could not be kept (or null).
     */
    public record Opened(DocumentState state, Weights painted, Timeline clip, boolean parts, short[] partLabels,
                         FitCheck check, String notice) {
    }

    /**
     * The edit that imports a picture into {@code doc}: the biped fitted to it, or (the rig not the
     * biped, the picture not fitted) the skeleton moved from the current picture's opaque area onto
     * the new one's.
     *
     * @param modeBefore the mode an undo goes back to
     * @throws InputException for a missing, corrupt or fully transparent picture; nothing changes
     */
    public static Imported importPicture(Document doc, Path file, Mode modeBefore) {
        BufferedImage img = PictureIO.read(file);
        AutoFit.Outcome fit = fitOrPlace(file, img, doc.rig(), opaqueOrFull(doc.picture()));
        CanvasMesh m = canvas(file, img, doc.settings());
        DocumentState after = new DocumentState(img, file.toAbsolutePath(), m, fit.rig(), doc.settings(), doc.pose());
        String name = file.getFileName() == null ? file.toString() : file.getFileName().toString();
        return new Imported(new ImportPictureEdit(doc, name, after, modeBefore), fit);
    }

    /**
     * A picture to start on: {@code template} (a rig fitted to a picture whose opaque box was
     * {@code templateBox}) fitted to it, or placed over its opaque area.
     *
     * @throws InputException for a missing, corrupt or fully transparent picture
     */
    public static Started pictureDocument(Path file, SkeletonData template, double[] templateBox, BindSettings s) {
        BufferedImage img = PictureIO.read(file);
        AutoFit.Outcome fit = fitOrPlace(file, img, template, templateBox);
        CanvasMesh m = canvas(file, img, s);
        return new Started(new DocumentState(img, file.toAbsolutePath(), m, fit.rig(), s, LocalPose.rest(fit.rig())), fit);
    }

    private static AutoFit.Outcome fitOrPlace(Path file, BufferedImage img, SkeletonData rig, double[] rigBox) {
        double[] box = PictureBounds.opaqueBox(img);
        if (box == null) {
            throw new InputException(file, "the picture is fully transparent: there is nothing to fit a skeleton to");
        }
        return AutoFit.orPlaced(img, rig, SkeletonEdits.placeOver(rig, rigBox, box));
    }

    private static CanvasMesh canvas(Path file, BufferedImage img, BindSettings s) {
        try {
            return s.canvasFor(img);
        } catch (IllegalArgumentException e) {
            throw new InputException(file, e.getMessage(), e);
        }
    }

    /**
     * Reads a project file and its picture.
     *
     * @throws InputException naming the project or picture file and the problem
     */
    public static Opened open(Path file) {
        return open(file, null);
    }

    /**
     * Reads a project file with {@code picture} in place of the picture it names (null: its own).
     * Painted weights that do not fit another picture's canvas are left out, with a notice.
     *
     * @throws InputException naming the project or picture file and the problem
     */
    public static Opened open(Path file, Path picture) {
        ProjectIO.Project p = ProjectIO.read(file);
        Path pic = picture == null ? p.picture() : picture.toAbsolutePath().normalize();
        BufferedImage img;
        try {
            img = PictureIO.read(pic);
        } catch (InputException e) {
            throw picture == null ? new InputException(file, "its picture " + e.getMessage(), e) : e;
        }
        CanvasMesh m = canvas(pic, img, p.settings());
        LocalPose pose = PoseIO.localPose(file, p.rig(), p.pose());
        Weights w = null;
        String notice = null;
        if (p.weights() != null) {
            try {
                w = WeightsIO.fromJson(file, p.weights(), p.rig(), m);
            } catch (InputException e) { // a picture changed since, or a damaged block: the project opens without them
                notice = "The painted weights of " + file.getFileName() + " do not fit " + pic.getFileName()
                        + (picture == null ? " (" + e.problem() + ")" : "") + "; the weights are computed afresh";
            }
        }
        Timeline clip = p.clip() != null ? p.clip() : Timeline.empty(null);
        short[] labels = null;
        if (p.partMap() != null) {
            try {
                PartGroups groups = PartGroups.of(p.rig());
                List<String> names = groups.names();
                labels = PartMapIO.labels(file, p.partMap(), names, img);
                List<String> swapped = PartSides.swapped(labels, img.getWidth(), groups);
                if (!swapped.isEmpty()) {
                    notice = (notice == null ? "" : notice + ". ") + "Parts lying on the other side from their bones (left and"
                            + " right swapped?), they follow the other limb when posed: " + String.join(", ", swapped)
                            + " in " + file.getFileName();
                }
                List<String> scattered = PartPieces.scattered(labels, img.getWidth(), img.getHeight(), names);
                if (!scattered.isEmpty()) {
                    notice = (notice == null ? "" : notice + ". ") + "Parts in many pieces, they come apart when posed (part brush"
                            + " joins them): " + String.join(", ", scattered.subList(0, Math.min(3, scattered.size())))
                            + (scattered.size() > 3 ? ", ..." : "") + " in " + file.getFileName();
                }
            } catch (InputException e) { // as the weights: the rig, pose and clip are still the user's
                notice = (notice == null ? "" : notice + ". ") + "The part map of " + file.getFileName() + " does not fit "
                        + pic.getFileName() + (picture == null ? " (" + e.problem() + ")" : "")
                        + "; the parts are found afresh, and saving replaces it";
            }
        }
        return new Opened(new DocumentState(img, pic, m, p.rig(), p.settings(), pose), w, clip, p.parts(), labels,
                FitCheck.of(p.unsure()), notice);
    }

    /**
     * The picture file a failure of {@link #open(Path)} is about, when the project itself was fine
     * but its picture is missing or unreadable (the user may locate it); else null.
     */
    public static Path unreadablePicture(InputException e) {
        return e.getMessage().contains(": its picture ") && e.getCause() instanceof InputException pe ? pe.file() : null;
    }

    /**
     * Saves a document as a project file, atomically.
     *
     * @param painted the painted weights in use, or null
     * @param parts   the part map in use when the body parts are on, else null (saved as off)
     * @param unsure  the joints of an automatic fit still to check
     * @throws IllegalStateException if the picture did not come from a file
     * @throws InputException if the file cannot be written
     */
    public static void save(Document doc, Path file, Weights painted, PartMap parts, List<UnsureJoint> unsure) {
        if (doc.picturePath() == null) {
            throw new IllegalStateException("the picture was not loaded from a file, so a project cannot refer to it");
        }
        String name = file.getFileName() == null ? "pose" : file.getFileName().toString().replaceFirst("\\.posegen$", "");
        SkeletonData rig = doc.rig();
        ProjectIO.write(file, new ProjectIO.Project(doc.picturePath(), rig, doc.settings(), doc.pose().toPose(name, rig),
                painted == null ? null : WeightsIO.toJson(painted, rig, doc.mesh()), doc.timeline(), parts != null,
                parts == null ? null : PartMapIO.toJson(parts.width(), parts.height(), parts.groups().names(), parts.labels()), unsure));
    }

    /** The picture's opaque box, or the whole picture when it has none. */
    static double[] opaqueOrFull(BufferedImage p) {
        double[] box = PictureBounds.opaqueBox(p);
        return box != null ? box : new double[]{0, 0, p.getWidth(), p.getHeight()};
    }
}
