package org.posegen.editor.tools;

/** Camera mouse control (thesis toolbar): drag to pan the view; a click selects the bone under it. */
public final class CameraTool extends Tool {
    private final DragGesture gesture = new DragGesture();
    private double lastX, lastY;

    @Override
    public String id() {
        return "camera";
    }

    @Override
    public String label() {
        return "Camera";
    }

    @Override
    public String hint(ToolContext c) {
        return "Drag to pan, wheel to zoom; click a bone to select it";
    }

    @Override
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return CursorKind.PAN;
    }

    @Override
    public CursorKind dragCursor() {
        return CursorKind.PAN;
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        gesture.press(p);
        lastX = p.x();
        lastY = p.y();
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (!gesture.track(p)) {
            return;
        }
        c.camera().panByScreen(p.x() - lastX, p.y() - lastY);
        lastX = p.x();
        lastY = p.y();
        c.repaint();
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (!gesture.moved()) {
            c.model().selectBone(boneUnder(c, p));
        }
        gesture.reset();
    }

    @Override
    public void cancel(ToolContext c) {
        gesture.reset();
    }
}
