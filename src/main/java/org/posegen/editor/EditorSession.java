package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.Set;
import java.util.concurrent.Executor;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentPart;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.document.Mode;
import org.posegen.editor.document.RigState;
import org.posegen.editor.edit.DocumentEdit;
import org.posegen.mesh.CanvasMesh;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Joints;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.Weights;

/**
 * The editor's session on one {@link Document}: the facade the tools and the Swing shell talk to.
 * It holds what is not the document: the mode (fit or pose), the selected bone, the undo {@link
 * History} and its save point, the project file, the gesture under way ({@link FitDrag}, {@link
 * RotateDrag}, {@link PaintStroke}), the {@link Binding} (weights, derived in the background) and
 * the {@link Display} (what the view draws).
 *
 * <p>Every change a user makes is one {@link DocumentEdit} ({@code editor.edit}) performed here;
 * a whole drag is one edit. After each operation the listeners hear once, with every {@link Change}
 * it made, when the session is consistent again (the drawn arrays fit the rig). The gestures are
 * in {@link Gestures}, the skeleton structure operations in {@link RigOperations}.
 *
 * <p>Confined to one thread (the Swing event thread in the editor): call every method there.
 */
public final class EditorSession implements AutoCloseable {
    /** How long fitting rests before the binding is recomputed in the background. */
    public static final long FIT_BIND_DELAY_MILLIS = 250;
    /** Length of a newly added bone at least, in picture pixels. */
    public static final double MIN_NEW_BONE_LENGTH = 20;

    private final Document doc;
    private final Binding binding;
    private final Display display = new Display();
    private final History history = new History();
    private final RigOperations rigOperations = new RigOperations(this);
    private final SessionEvents events = new SessionEvents();
    private Path projectFile;
    private Joints joints;
    private Skeleton poseSkeleton;
    private Mode mode;
    private int selected = -1;
    private final Gestures gestures = new Gestures(this);
    private final PoseOperations posing = new PoseOperations(this);
    private final DocumentLoader loader = new DocumentLoader(this);
    private final BodyParts parts;
    private final Notices notices = new Notices();

    /**
     * A session on a document, in the given mode, with an empty history. Binding is requested at
     * once; call {@link #bindNow()} to have it before the first frame.
     *
     * @param editorThread runs background results on the editor's thread ({@code SwingUtilities::invokeLater})
     */
    public EditorSession(Executor editorThread, DocumentState document, Mode mode) {
        this.doc = new Document(document);
        this.mode = mode;
        this.parts = new BodyParts(this, editorThread);
        this.binding = new Binding(editorThread, doc, display, this::fire, () -> {
            writeDisplay();
            fire(Change.POSE);
        });
        batch(() -> {
            react(EnumSet.allOf(DocumentPart.class), 0);
            fire(Change.PICTURE);
        });
    }

    // ------------------------------------------------------------------ listeners

    public void addListener(SessionListener l) {
        events.add(l);
    }

    public void removeListener(SessionListener l) {
        events.remove(l);
    }

    /** Notes a change; heard by the listeners at the end of the outermost {@link #batch}. */
    void fire(Change c) {
        events.fire(c);
    }

    /** Runs {@code body} as one operation: the listeners hear of its changes once, when it is done. */
    void batch(Runnable body) {
        events.batch(body);
    }

    // ------------------------------------------------------------------ reading

    /** The document (read it; change it only through edits, see {@link #perform}). */
    public Document document() {
        return doc;
    }

    /** What the view draws. */
    public Display display() {
        return display;
    }

    public BufferedImage picture() {
        return doc.picture();
    }

    /** The canvas mesh (immutable; what is drawn is at {@link #positions()}). */
    public CanvasMesh mesh() {
        return doc.mesh();
    }

    /** The vertex positions as drawn: rest in fit mode or while unbound, else deformed; the live array. */
    public float[] positions() {
        return display.positions();
    }

    public SkeletonData rig() {
        return doc.rig();
    }

    public BindSettings settings() {
        return doc.settings();
    }

    /** The document's pose (during a rotation drag: the pose it started from). */
    public LocalPose pose() {
        return doc.pose();
    }

    /** The control points of the rest skeleton. */
    public Joints joints() {
        return joints;
    }

    /** Control points as drawn, {@code x y} per joint: the live array in fit mode, null in pose mode. */
    public float[] controlPoints() {
        return mode == Mode.FIT ? display.controlPoints() : null;
    }

    public Mode mode() {
        return mode;
    }

    /** The selected bone, or -1. */
    public int selectedBone() {
        return selected;
    }

    public boolean isBound() {
        return binding.isBound();
    }

    /** The bound character, or null while unbound. Its mesh is {@link #mesh()}. */
    public RiggedCharacter character() {
        return binding.character();
    }

    public Path projectFile() {
        return projectFile;
    }

    public boolean isDirty() {
        return !history.atSavePoint();
    }

    public boolean canUndo() {
        return !inGesture() && history.canUndo();
    }

    public boolean canRedo() {
        return !inGesture() && history.canRedo();
    }

    /** "Undo Rotate upper_arm_l by 35°", or "Undo" when there is nothing to undo. */
    public String undoName() {
        return history.canUndo() ? history.getUndoPresentationName() : "Undo";
    }

    public String redoName() {
        return history.canRedo() ? history.getRedoPresentationName() : "Redo";
    }

    /** True while a drag gesture (fitting or rotating) is under way. */
    public boolean inGesture() {
        return gestures.inGesture();
    }

    /** The gestures: fitting and rotation drags, brush strokes. */
    public Gestures gestures() {
        return gestures;
    }

    /** The skeleton structure operations: add, delete, rename bones, reach, draw order, other rigs. */
    public RigOperations rigOperations() {
        return rigOperations;
    }

    /** The session's rig state: rig, pose and selection (what rig edits hold). */
    RigState rigState() {
        return new RigState(doc.rig(), doc.pose(), selected);
    }

    // ------------------------------------------------------------------ selection and mode

    /** Selects a bone (-1 for none). Not an edit. */
    public void selectBone(int bone) {
        if (bone < -1 || bone >= doc.rig().boneCount()) {
            throw new IllegalArgumentException("no bone " + bone + " (the rig has " + doc.rig().boneCount() + ")");
        }
        if (bone != selected) {
            selected = bone;
            fire(Change.SELECTION);
        }
    }

    /** Fit mode shows and edits the rest pose; pose mode shows the pose. Entering pose mode binds at once. */
    public void setMode(Mode m) {
        if (m == mode) {
            return;
        }
        batch(() -> {
            gestures.cancelGesture();
            endPreview();
            mode = m;
            if (m == Mode.POSE) {
                binding.update(0);
            }
            refreshDisplay();
            fire(Change.MODE);
        });
    }

    /** Binds now on this thread if the binding is not current (start-up, export, tests). */
    public void bindNow() {
        batch(binding::bindNow);
    }

    /** Makes the binding current (from the cache at once, else in the background). */
    void rebind() {
        batch(() -> binding.update(0));
    }

    /** The binding: weights in use, background binding, painted weights, weights under a point. */
    public Binding binding() {
        return binding;
    }

    /** Pose operations: turning bones, stored poses, the rest pose. */
    public PoseOperations posing() {
        return posing;
    }

    /** The body parts: on or off, the part map, tinted display, part brush and cut. */
    public BodyParts parts() {
        return parts;
    }

    /** Importing pictures, opening and saving projects. */
    public DocumentLoader loader() {
        return loader;
    }

    // ------------------------------------------------------------------ edits and history

    /** Performs an edit made on {@link #document()} and records it as one undoable step. */
    public void perform(DocumentEdit e) {
        batch(() -> {
            step(e, e::perform, true);
            history.addEdit(e);
        });
    }

    /** Records an edit a gesture already applied while it ran (a brush stroke) as one undoable step. */
    void record(DocumentEdit e) {
        history.addEdit(e);
        fire(Change.DOCUMENT);
    }

    public void undo() {
        batch(() -> {
            gestures.cancelGesture();
            endPreview();
            if (history.canUndo()) {
                step((DocumentEdit) history.current(), history::undo, false);
            }
        });
    }

    public void redo() {
        batch(() -> {
            gestures.cancelGesture();
            endPreview();
            if (history.canRedo()) {
                step((DocumentEdit) history.next(), history::redo, true);
            }
        });
    }

    /** Runs {@code action} (doing or undoing {@code e}) as one document change and follows it: mode, selection, binding, display. */
    private void step(DocumentEdit e, Runnable action, boolean after) {
        gestures.cancelGesture();
        display.endPreview();
        boolean hadPaint = doc.paintedNow() != null;
        Set<DocumentPart> parts = doc.change(action);
        Mode m = e.mode(after);
        if (m != null && m != mode) {
            mode = m;
            fire(Change.MODE);
        }
        e.selection(after).ifPresent(b -> {
            selected = b < doc.rig().boneCount() ? b : -1;
            fire(Change.SELECTION);
        });
        boolean moved = parts.contains(DocumentPart.RIG) || parts.contains(DocumentPart.PICTURE);
        react(parts, moved && mode == Mode.FIT ? FIT_BIND_DELAY_MILLIS : 0);
        notices.paint(hadPaint, doc.paintedNow() != null, doc.settings().method());
        fire(Change.DOCUMENT);
    }

    /** Follows a document change made outside an edit (painting): binding and display. */
    void follow(Set<DocumentPart> parts) {
        react(parts, 0);
    }

    /** The painted weights in use were changed in place by a brush dab. */
    void weightsPainted(Weights w) {
        batch(() -> {
            binding.weightsChangedInPlace(w);
            refreshDisplay();
            fire(Change.WEIGHTS);
        });
    }

    /** Redraws after a live change (a drag step): one {@link Change#POSE}. */
    void redraw() {
        batch(this::refreshDisplay);
    }

    /** Leaves preview and gestures for an edit in pose mode. */
    void toPoseMode() {
        gestures.cancelGesture();
        setMode(Mode.POSE);
        endPreview();
    }

    /** Follows a document change: what derives from the rig, the binding and the display. */
    private void react(Set<DocumentPart> parts, long bindDelay) {
        if (parts.contains(DocumentPart.RIG) || parts.contains(DocumentPart.PICTURE)) {
            joints = Joints.of(doc.rig());
            poseSkeleton = new Skeleton(doc.rig());
            display.resize(doc.rig(), joints);
            writeDisplay(); // the drawn arrays must fit the new rig before anything reads them
        }
        if (parts.contains(DocumentPart.WEIGHTS)) {
            RiggedCharacter c = binding.character();
            Weights w = doc.paintedNow();
            if (c != null && w != null && c.weights() == w) {
                binding.weightsChangedInPlace(w); // a stroke undone or redone on the map in use
            } else {
                binding.forget();
            }
            fire(Change.WEIGHTS);
        }
        binding.update(bindDelay);
        for (DocumentPart p : parts) {
            switch (p) {
                case PICTURE -> fire(Change.PICTURE);
                case RIG -> fire(Change.RIG);
                case SETTINGS -> fire(Change.SETTINGS);
                case TIMELINE -> fire(Change.TIMELINE);
                default -> { }
            }
        }
        refreshDisplay();
    }

    /** Leaves a notice for the user about the change being made (shown after it). */
    void notice(String n) {
        notices.set(n);
    }

    /**
     * A message for the user about the last change, then null until the next one: whether painted
     * weights went out of use or came back (undo). The editor shows it after each {@link Change#DOCUMENT}.
     */
    public String takeNotice() {
        return notices.take();
    }

    // ------------------------------------------------------------------ preview

    /** Shows intermediate rotations without changing the document (a tween); any change, or {@link #endPreview()}, ends it. */
    public void previewRotations(double[] r) {
        if (r.length != doc.rig().boneCount()) {
            throw new IllegalArgumentException("rotations has " + r.length + " values, needs " + doc.rig().boneCount());
        }
        display.preview(r);
        batch(this::refreshDisplay);
    }

    /** Stops showing a preview. */
    public void endPreview() {
        if (display.endPreview()) {
            batch(this::refreshDisplay);
        }
    }

    public boolean isPreviewing() {
        return display.isPreviewing();
    }

    // ------------------------------------------------------------------ picture and project (see DocumentLoader)

    /** Starts afresh on a document: history cleared, not dirty. @param project its project file, or null */
    public void replaceDocument(DocumentState d, Mode m, Path project) {
        batch(() -> {
            gestures.cancelGesture();
            display.endPreview();
            binding.reset();
            mode = m;
            selected = -1;
            Set<DocumentPart> parts = doc.change(() -> {
                doc.clearPainted();
                doc.install(d);
            });
            history.discardAllEdits();
            history.markSaved(); // the state opened: clean
            projectFile = project;
            react(parts, 0);
            fire(Change.MODE);
            fire(Change.SELECTION);
            fire(Change.DOCUMENT);
        });
    }

    // ------------------------------------------------------------------ display

    /** Rewrites what is drawn and tells the listeners. */
    private void refreshDisplay() {
        writeDisplay();
        fire(Change.POSE);
    }

    /** Rewrites what is drawn for the current state; does not allocate. */
    private void writeDisplay() {
        FitDrag f = gestures.fitDrag();
        PoseDrag r = gestures.poseDrag();
        if (f != null) {
            display.showDrag(f.work(), joints, doc.mesh());
        } else if (mode == Mode.FIT) {
            display.showRest(doc.rig(), joints, doc.mesh());
        } else {
            RiggedCharacter c = binding.character();
            Skeleton s = c != null ? c.skeleton() : poseSkeleton;
            if (display.isPreviewing()) {
                LocalPose.apply(s, display.previewRotations());
            } else if (r != null) {
                LocalPose.apply(s, r.rotations());
            } else {
                doc.pose().applyTo(s);
            }
            display.showPose(s, c, doc.mesh());
        }
    }

    /** The project file is now {@code file}, the document as saved there (after a save) or, if not {@code clean}, changed. */
    void saved(Path file, boolean clean) {
        projectFile = file.toAbsolutePath();
        history.markSaved(clean);
        fire(Change.DOCUMENT);
    }

    void checkBone(int bone) {
        if (bone < 0 || bone >= doc.rig().boneCount()) {
            throw new IllegalArgumentException("no bone " + bone + " (the rig has " + doc.rig().boneCount() + ")");
        }
    }

    /** Stops the background binder and cutting. */
    @Override
    public void close() {
        binding.close();
        parts.close();
    }
}
