package org.posegen.editor.tools;

import java.util.Arrays;

import org.posegen.editor.BodyParts;
import org.posegen.picking.Camera;

/**
 * The cut tool: draw a stroke where two parts should meet (across an arm where it touches the
 * body, say) and the two parts near it are separated along it: each side of the stroke goes to the
 * part that holds more of it, within the circle's radius of the stroke (on the rest picture: the tool
 * works in fit mode). One stroke is one undoable edit. Does nothing while the body parts are off.
 */
public final class PartCutTool extends PartTool {
    private float[] stroke = new float[64];
    private int points;
    private double lastX, lastY;

    public PartCutTool() {
        super(24);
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
    protected String howTo() {
        return "draw a line where two parts should meet; they are separated along it within "
                + Math.round(radiusPx) + " px";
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
        if (points >= 2 && parts.map() != null) { // while the map is being made the stroke does nothing, as the hint says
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
