package org.posegen.editor.tools;

/** Camera mouse control (thesis toolbar): drag to pan the view; a click selects the bone under it. */
public final class CameraTool extends Tool {
    private double lastX, lastY, pressX, pressY;
    private boolean dragging;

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
        lastX = pressX = p.x();
        lastY = pressY = p.y();
        dragging = false;
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (!dragging && !beyondThreshold(pressX, pressY, p)) {
            return;
        }
        dragging = true;
        c.camera().panByScreen(p.x() - lastX, p.y() - lastY);
        lastX = p.x();
        lastY = p.y();
        c.repaint();
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (!dragging) {
            c.model().selectBone(boneUnder(c, p));
        }
        dragging = false;
    }

    @Override
    public void cancel(ToolContext c) {
        dragging = false;
    }
}
