package org.posegen.editor.tools;

import org.posegen.editor.EditorSession;
import org.posegen.editor.IkDrag;
import org.posegen.editor.document.Mode;
import org.posegen.picking.Camera;

/**
 * Inverse kinematics (posing): drag a bone, say a hand, a forearm, a foot or a shin (or the picture
 * where that bone moves it most), and its end follows the pointer while the bone and its parent turn (two-bone IK; the elbow or knee keeps
 * the side it bends to); with Shift the grandparent turns too ({@value #LONG_CHAIN} bones). The
 * end keeps its offset from the pointer, so it does not jump. One drag is one undoable edit.
 */
public final class IkTool extends Tool {
    /** Bones a drag turns. */
    public static final int CHAIN = 2;
    /** Bones a drag with Shift turns. */
    public static final int LONG_CHAIN = 3;

    private final DragGesture gesture = new DragGesture();
    private int bone = -1;
    private boolean longChain;
    private double pressX, pressY;
    private double grabX, grabY;

    @Override
    public String id() {
        return "ik";
    }

    @Override
    public String label() {
        return "Inverse kinematics";
    }

    @Override
    public Mode mode() {
        return Mode.POSE;
    }

    @Override
    public String hint(ToolContext c) {
        return "IK: drag a hand, forearm, foot or shin and the limb follows (its bone and the one above it); "
                + "Shift turns " + LONG_CHAIN + " bones";
    }

    @Override
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return boneOrPictureUnder(c, p) >= 0 ? CursorKind.HAND : CursorKind.DEFAULT;
    }

    @Override
    public CursorKind dragCursor() {
        return CursorKind.MOVE;
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        EditorSession m = c.model();
        m.setMode(Mode.POSE);
        bone = boneOrPictureUnder(c, p);
        longChain = p.shift();
        pressX = p.x();
        pressY = p.y();
        gesture.press(p);
        m.selectBone(bone);
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (bone < 0) {
            return;
        }
        EditorSession m = c.model();
        Camera cam = c.camera();
        double px = cam.toPictureX(p.x()), py = cam.toPictureY(p.y());
        if (!gesture.moved()) {
            if (!gesture.track(p)) {
                return;
            }
            IkDrag d = m.gestures().beginIk(bone, longChain ? LONG_CHAIN : CHAIN);
            // where the bone's end sits relative to the press point
            grabX = d.startEndX() - cam.toPictureX(pressX);
            grabY = d.startEndY() - cam.toPictureY(pressY);
        }
        m.gestures().reachTo(px + grabX, py + grabY);
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (bone >= 0 && gesture.moved()) {
            c.model().gestures().endGesture();
        }
        gesture.reset();
        bone = -1;
    }

    @Override
    public void cancel(ToolContext c) {
        gesture.reset();
        bone = -1;
        super.cancel(c);
    }
}
