package org.posegen.editor.tools;

import java.util.Arrays;

import org.posegen.editor.BodyParts;
import org.posegen.editor.document.Mode;
import org.posegen.picking.Camera;

/**
 * The cut tool: draw a stroke where two parts should meet (across an arm where it touches the
 * body, say) and the two parts near it are separated along it: each side of the stroke goes to the
 * part that holds more of it, within the circle's radius of the stroke (on the rest picture: the tool
 * works in fit mode). One stroke is one undoable edit. Does nothing while the body parts are off.
 */
public final class PartCutTool extends Tool {
    private double radiusPx = 24;
    private float[] stroke = new float[64];
    private int points;
    private double lastX, lastY;

    /** How far from the stroke pixels change, screen pixels. */
    @Override
    public double brushRadiusPx() {
        return radiusPx;
    }

    @Override
    public String id() {
        return "part-cut";
    }

    @Override
    public String label() {
        return "Cut parts";
    }

    @Override
    public Mode mode() {
        return Mode.FIT;
    }

    @Override
    public String hint(ToolContext c) {
        if (!c.model().parts().on()) {
            return "Cut parts: the body parts are off (Skinning ▸ Body Parts turns them on)";
        }
        return "Cut parts: draw a line where two parts should meet; they are separated along it within "
                + Math.round(radiusPx) + " px";
    }

    @Override
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return CursorKind.HAND;
    }

    @Override
    public CursorKind dragCursor() {
        return CursorKind.HAND;
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        points = 0;
        if (c.model().parts().on()) {
            add(c, p);
        }
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (points > 0 && Math.hypot(p.x() - lastX, p.y() - lastY) >= 2) {
            add(c, p);
        }
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (points == 0) {
            return;
        }
        add(c, p);
        BodyParts parts = c.model().parts();
        if (points >= 2) {
            parts.cut(Arrays.copyOf(stroke, 2 * points), radiusPx / c.camera().scale());
        }
        points = 0;
    }

    @Override
    public void cancel(ToolContext c) {
        points = 0;
    }

    /** The stroke drawn so far, x y per point in picture pixels (a new array; empty when none). */
    public float[] stroke() {
        return Arrays.copyOf(stroke, 2 * points);
    }

    private void add(ToolContext c, Pointer p) {
        Camera cam = c.camera();
        if (2 * points + 2 > stroke.length) {
            stroke = Arrays.copyOf(stroke, 2 * stroke.length);
        }
        double x = cam.toPictureX(p.x()), y = cam.toPictureY(p.y());
        if (points > 0 && Math.hypot(x - stroke[2 * points - 2], y - stroke[2 * points - 1]) < 1e-6) {
            return; // the same point again (the release where the last drag ended)
        }
        stroke[2 * points] = (float) x;
        stroke[2 * points + 1] = (float) y;
        points++;
        lastX = p.x();
        lastY = p.y();
    }
}
