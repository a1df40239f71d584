package org.posegen.editor.tools;

import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.math.Angles;
import org.posegen.picking.Camera;

/**
 * Rotate counter-clockwise or clockwise (posing): a click turns the bone under the pointer by the
 * rotation step about its start, children following; a drag turns it live to follow the pointer.
 * Where no bone is under the pointer, the bone that moves that part of the picture most is taken,
 * so the picture itself can be grabbed. One click or one drag is one undoable edit.
 */
public final class RotateTool extends Tool {
    private final int direction;
    private int bone = -1;
    private final DragGesture gesture = new DragGesture();
    private double lastAngle;

    /** @param counterClockwise the direction a click turns */
    public RotateTool(boolean counterClockwise) {
        this.direction = counterClockwise ? 1 : -1;
    }

    @Override
    public String id() {
        return direction > 0 ? "rotate-ccw" : "rotate-cw";
    }

    @Override
    public String label() {
        return direction > 0 ? "Rotate counter-clockwise" : "Rotate clockwise";
    }

    @Override
    public Mode mode() {
        return Mode.POSE;
    }

    @Override
    public String hint(ToolContext c) {
        String dir = direction > 0 ? "counter-clockwise" : "clockwise";
        String step = new java.text.DecimalFormat("0.###", java.text.DecimalFormatSymbols.getInstance(java.util.Locale.ROOT))
                .format(Math.toDegrees(c.rotationStep()));
        if (!c.model().isBound()) {
            return "Binding the picture to the skeleton... click a bone to turn it " + step + "° " + dir;
        }
        return "Posing: click a bone to turn it " + step + "° " + dir + ", drag to turn it freely; arrow keys 1° (Shift 10°)";
    }

    @Override
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return boneOrPictureUnder(c, p) >= 0 ? CursorKind.HAND : CursorKind.DEFAULT;
    }

    @Override
    public CursorKind dragCursor() {
        return CursorKind.ROTATE;
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        EditorSession m = c.model();
        m.setMode(Mode.POSE);
        bone = boneOrPictureUnder(c, p);
        gesture.press(p);
        m.selectBone(bone);
        if (bone >= 0) {
            lastAngle = pointerAngle(c, p);
        }
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (bone < 0) {
            return;
        }
        EditorSession m = c.model();
        if (!gesture.moved()) {
            if (!gesture.track(p)) {
                return;
            }
            m.gestures().beginRotation(bone);
        }
        double a = pointerAngle(c, p);
        if (Double.isNaN(a)) {
            return; // too close to the bone's start to tell a direction
        }
        if (Double.isNaN(lastAngle)) {
            lastAngle = a;
            return;
        }
        double delta = Angles.shortestRotation(lastAngle, a);
        lastAngle = a;
        if (delta != 0) {
            m.gestures().rotateLive(delta);
        }
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (bone < 0) {
            return;
        }
        if (gesture.moved()) {
            c.model().gestures().endGesture();
        } else {
            c.model().posing().rotateBone(bone, direction * c.rotationStep(), false);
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

    /** The screen angle from the bone's start to the pointer, or NaN within 2 screen pixels of the start. */
    private double pointerAngle(ToolContext c, Pointer p) {
        Camera cam = c.camera();
        float[] s = c.model().display().segments();
        double sx = s[4 * bone], sy = s[4 * bone + 1];
        double px = cam.toPictureX(p.x()), py = cam.toPictureY(p.y());
        double d = Math.hypot(px - sx, py - sy) * cam.scale();
        return d < 2 ? Double.NaN : Angles.boneAngle(sx, sy, px, py);
    }
}
