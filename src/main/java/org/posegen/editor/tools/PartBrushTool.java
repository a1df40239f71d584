package org.posegen.editor.tools;

import org.posegen.editor.BodyParts;
import org.posegen.picking.Camera;

/**
 * The part brush: press inside the part that should grow and drag over the pixels it should take
 * from the others (a round brush, on the rest picture: the tool works in fit mode). One stroke is
 * one undoable edit. Does nothing while the body parts are off.
 */
public final class PartBrushTool extends PartTool {
    private double lastX, lastY;

    public PartBrushTool() {
        super(14);
    }

    @Override
    public String id() {
        return "part-brush";
    }

    @Override
    public String label() {
        return "Part brush";
    }

    @Override
    protected String howTo() {
        return "press inside a part and drag over pixels it should take from another part; brush "
                + Math.round(radiusPx) + " px";
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        BodyParts parts = c.model().parts();
        if (!parts.on()) {
            return;
        }
        Camera cam = c.camera();
        int part = parts.partAt(cam.toPictureX(p.x()), cam.toPictureY(p.y()));
        if (part < 0) {
            return; // pressed on the background: no part to grow
        }
        parts.beginBrush(part);
        dab(c, p);
    }

    /** Dabs a quarter radius apart along the way from the last dab, so a fast drag (or merged mouse events) leaves no gaps. */
    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (!c.model().parts().brushing()) {
            return;
        }
        double step = Math.max(1, radiusPx / 4), d = Math.hypot(p.x() - lastX, p.y() - lastY);
        int n = (int) Math.floor(d / step);
        double x0 = lastX, y0 = lastY;
        for (int k = 1; k <= n; k++) {
            dab(c, Pointer.at(x0 + (p.x() - x0) * k * step / d, y0 + (p.y() - y0) * k * step / d));
        }
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        BodyParts parts = c.model().parts();
        if (parts.brushing()) {
            dab(c, p);
            parts.endBrush();
        }
    }

    @Override
    public void cancel(ToolContext c) {
        c.model().parts().cancelBrush();
    }

    private void dab(ToolContext c, Pointer p) {
        Camera cam = c.camera();
        lastX = p.x();
        lastY = p.y();
        c.model().parts().brushDab(cam.toPictureX(p.x()), cam.toPictureY(p.y()), radiusPx / cam.scale());
    }
}
