package org.posegen.editor;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.Mode;
import org.posegen.editor.edit.DocumentEdit;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.WeightBrush;
import org.posegen.skinning.Weights;

/**
 * The session's gestures, at most one drag at a time: a fitting drag ({@link FitDrag}), a rotation
 * drag ({@link RotateDrag}), a limb dragged by inverse kinematics ({@link IkDrag}) or a brush stroke
 * ({@link PaintStroke}). Each shows its work live
 * through the session's {@link Display} and ends in exactly one edit, or none when it changed
 * nothing. Reached through {@link EditorSession#gestures()}; confined to the editor's thread.
 */
public final class Gestures {
    private final EditorSession session;
    private FitDrag fitDrag;
    private RotateDrag rotateDrag;
    private IkDrag ikDrag;
    private PaintStroke stroke;
    private WeightBrush brush;
    private CanvasMesh brushMesh;
    private SkeletonData brushRig;

    Gestures(EditorSession session) {
        this.session = session;
    }

    /** The fitting drag under way, or null. */
    FitDrag fitDrag() {
        return fitDrag;
    }

    /** The drag posing the character under way (rotation or IK), or null. */
    PoseDrag poseDrag() {
        return rotateDrag != null ? rotateDrag : ikDrag;
    }

    /** True while a drag (fitting, rotating or IK) is under way. */
    public boolean inGesture() {
        return fitDrag != null || rotateDrag != null || ikDrag != null;
    }

    private void requireNone() {
        if (inGesture()) {
            throw new IllegalStateException("a " + (fitDrag != null ? "fitting" : rotateDrag != null ? "rotation" : "IK")
                    + " drag is under way");
        }
    }

    // ------------------------------------------------------------------ fitting

    /** Starts dragging a control point (fit mode). */
    public void beginJointDrag(int joint) {
        requireNone();
        session.setMode(Mode.FIT);
        fitDrag = FitDrag.joint(session.rig(), session.joints(), joint).within(limits());
    }

    /** Moves the dragged joint to (x, y); a move giving a bone zero length is ignored. @return whether it moved */
    public boolean dragJointTo(double x, double y) {
        if (fitDrag == null || !fitDrag.isJoint()) {
            throw new IllegalStateException("no joint drag is under way");
        }
        if (!fitDrag.moveJointTo(x, y)) {
            return false;
        }
        session.redraw();
        return true;
    }

    /** Starts dragging a bone by its middle (fit mode): it moves with its whole subtree. */
    public void beginBoneMove(int bone) {
        requireNone();
        session.setMode(Mode.FIT);
        fitDrag = FitDrag.bone(session.rig(), bone).within(limits());
    }

    /** Moves the dragged bone and its subtree to (dx, dy) picture pixels from where the drag began. */
    public void dragBoneBy(double dx, double dy) {
        if (fitDrag == null || fitDrag.isJoint()) {
            throw new IllegalStateException("no bone drag is under way");
        }
        fitDrag.moveBoneBy(dx, dy);
        session.redraw();
    }

    /** Where a fitting drag may take joints: the picture plus a margin. */
    private double[] limits() {
        return FitDrag.pictureLimits(session.picture().getWidth(), session.picture().getHeight());
    }

    // ------------------------------------------------------------------ rotating

    /** Starts turning a bone live (pose mode). */
    public void beginRotation(int bone) {
        session.checkBone(bone);
        requireNone();
        session.batch(() -> {
            session.setMode(Mode.POSE);
            LocalPose start = session.posing().shownPose(); // the playhead's pose, when it is shown
            session.endPreview();
            rotateDrag = new RotateDrag(start, bone);
            session.selectBone(bone);
        });
    }

    /** Turns the bone of the rotation drag further by {@code radians} (counter-clockwise on screen). */
    public void rotateLive(double radians) {
        if (rotateDrag == null) {
            throw new IllegalStateException("no rotation drag is under way");
        }
        rotateDrag.rotate(radians);
        session.redraw();
    }

    /** The local rotation of a bone as shown: the drag's while one poses it, a preview's (the playhead's, a tween's), else the document's. */
    public double shownRotation(int bone) {
        PoseDrag d = poseDrag();
        return d != null ? d.rotations()[bone] : session.isPreviewing() ? session.display().previewRotations()[bone]
                : session.pose().rotation(bone);
    }

    /** How far the current rotation drag has turned its bone, radians. */
    public double gestureRotation() {
        return rotateDrag != null ? rotateDrag.radians() : 0;
    }

    // ------------------------------------------------------------------ inverse kinematics

    /**
     * Starts dragging the end of a bone (pose mode) from the pose shown: the bone and its parent
     * ({@code chain} 2), or a longer chain, follow.
     */
    public IkDrag beginIk(int bone, int chain) {
        session.checkBone(bone);
        requireNone();
        session.batch(() -> {
            session.setMode(Mode.POSE);
            LocalPose start = session.posing().shownPose();
            session.endPreview();
            ikDrag = new IkDrag(session.rig(), start, bone, chain);
            session.selectBone(bone);
        });
        return ikDrag;
    }

    /** Places the end of the IK drag's bone at (x, y) picture pixels, as near as its chain reaches. */
    public void reachTo(double x, double y) {
        if (ikDrag == null) {
            throw new IllegalStateException("no IK drag is under way");
        }
        ikDrag.reachTo(x, y);
        session.redraw();
    }

    // ------------------------------------------------------------------ ending a drag

    /** Ends the drag: its one edit, if it changed anything. */
    public void endGesture() {
        session.batch(() -> {
            FitDrag f = fitDrag;
            RotateDrag r = rotateDrag;
            IkDrag k = ikDrag;
            fitDrag = null;
            rotateDrag = null;
            ikDrag = null;
            Document doc = session.document();
            DocumentEdit e = null;
            try {
                e = f != null ? f.finish(doc, session.joints(), session.rigState()) : r != null ? r.finish(doc)
                        : k != null ? k.finish(doc) : null;
            } finally {
                if (e == null && (f != null || r != null || k != null)) {
                    session.redraw(); // ended where it began (or failed): show the document again
                }
            }
            if (e != null) {
                session.perform(e);
            }
        });
    }

    /** Abandons the drag, putting back what it showed. */
    public void cancelGesture() {
        if (inGesture()) {
            fitDrag = null;
            rotateDrag = null;
            ikDrag = null;
            session.redraw();
        }
    }

    // ------------------------------------------------------------------ painting weights

    /**
     * Starts a brush stroke on a bone's weights; the weights in use become the document's own
     * (painted) map. Needs a binding.
     *
     * @throws IllegalStateException while the picture is not bound
     */
    public void beginPaint(int bone, WeightBrush.Mode mode) {
        session.checkBone(bone);
        requireNone();
        if (!session.isBound()) {
            throw new IllegalStateException("the picture is not bound yet; wait until the binding is done");
        }
        session.batch(() -> {
            session.endPreview();
            Document doc = session.document();
            Weights w = doc.paintedNow();
            if (w == null) {
                Weights copy = session.character().weights().copy();
                session.follow(doc.change(() -> doc.setPainted(doc.weightKey(), copy)));
                w = copy;
            }
            if (brush == null || brushMesh != doc.mesh() || brushRig != doc.rig()) {
                brush = new WeightBrush(doc.mesh(), doc.rig());
                brushMesh = doc.mesh();
                brushRig = doc.rig();
            }
            stroke = new PaintStroke(doc.weightKey(), w, bone, mode);
            session.selectBone(bone);
        });
    }

    /**
     * One dab of the stroke at (x, y) in picture pixels, on the picture as shown (posed or at rest).
     *
     * @return whether any weight changed
     */
    public boolean paintDab(double x, double y, double radius, double strength) {
        if (stroke == null) {
            throw new IllegalStateException("no brush stroke is under way");
        }
        if (!stroke.dab(brush, session.positions(), x, y, radius, strength)) {
            return false;
        }
        session.weightsPainted(stroke.weights());
        return true;
    }

    /** Ends the brush stroke: its one edit (already applied while painting), if it changed anything. */
    public void endPaint() {
        PaintStroke s = stroke;
        stroke = null;
        DocumentEdit e = s == null ? null : s.finish(session.document(), session.rig());
        if (e != null) {
            session.record(e);
        }
    }

    /** Abandons a brush stroke, putting back what it changed. */
    public void cancelPaint() {
        PaintStroke s = stroke;
        stroke = null;
        if (s != null) {
            Document doc = session.document();
            session.batch(() -> session.follow(doc.change(() -> s.cancel(doc))));
        }
    }
}
