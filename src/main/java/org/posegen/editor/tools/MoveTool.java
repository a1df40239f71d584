package org.posegen.editor.tools;

import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.picking.Camera;
import org.posegen.picking.Picker;

/**
 * Move bone positions (fitting, in the rest pose): dragging a control point moves that joint,
 * every bone end there with it; dragging a bone's middle moves the bone with its whole subtree.
 * The picture does not move. One drag is one undoable edit.
 */
public final class MoveTool extends Tool {
    private enum Drag { NONE, JOINT, BONE }

    private Drag drag = Drag.NONE;
    private final DragGesture gesture = new DragGesture();
    private double grabX, grabY;

    @Override
    public String id() {
        return "move";
    }

    @Override
    public String label() {
        return "Move bone positions";
    }

    @Override
    public Mode mode() {
        return Mode.FIT;
    }

    @Override
    public String hint(ToolContext c) {
        int check = c.model().display().fitCheck().toCheck(c.model().rig()).size();
        return (check == 0 ? "" : check + (check == 1 ? " joint" : " joints") + " to check (red). ")
                + "Fitting: drag a yellow control point to move a joint, drag a bone to move it with its children;"
                + " the picture is bound again when you let go";
    }

    @Override
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return c.pick(p.x(), p.y()).isNone() ? CursorKind.DEFAULT : CursorKind.HAND;
    }

    @Override
    public CursorKind dragCursor() {
        return CursorKind.MOVE;
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        EditorSession m = c.model();
        m.setMode(Mode.FIT);
        Camera cam = c.camera();
        Picker.Hit h = c.pick(p.x(), p.y());
        gesture.press(p);
        double px = cam.toPictureX(p.x()), py = cam.toPictureY(p.y());
        switch (h.kind) {
            case CONTROL_POINT -> {
                m.selectBone(m.joints().primaryBone(h.index));
                m.gestures().beginJointDrag(h.index);
                // Keep the grab offset, so a joint does not jump to the pointer.
                grabX = m.joints().x(h.index) - px;
                grabY = m.joints().y(h.index) - py;
                drag = Drag.JOINT;
            }
            case BONE -> {
                m.selectBone(h.index);
                m.gestures().beginBoneMove(h.index);
                grabX = px;
                grabY = py;
                drag = Drag.BONE;
            }
            default -> {
                m.selectBone(-1);
                drag = Drag.NONE;
            }
        }
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (drag == Drag.NONE || !gesture.track(p)) {
            return;
        }
        Camera cam = c.camera();
        double px = cam.toPictureX(p.x()), py = cam.toPictureY(p.y());
        if (drag == Drag.JOINT) {
            c.model().gestures().dragJointTo(round(px + grabX), round(py + grabY));
        } else {
            c.model().gestures().dragBoneBy(round(px - grabX), round(py - grabY));
        }
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (drag != Drag.NONE) {
            drag = Drag.NONE;
            c.model().gestures().endGesture();
        }
    }

    @Override
    public void cancel(ToolContext c) {
        drag = Drag.NONE;
        super.cancel(c);
    }

    /** Positions are kept to a tenth of a pixel: finer than a user can see, tidy in rig files. */
    private static double round(double v) {
        return Math.round(v * 10) / 10.0;
    }
}
