package org.posegen.editor.tools;

import org.posegen.editor.document.Mode;
import org.posegen.mesh.CanvasMesh;
import org.posegen.picking.RayTriangle;
import org.posegen.scene.RiggedCharacter;

/**
 * A pointer tool: what the primary mouse button does on the view. The view calls {@link #pressed},
 * then any number of {@link #dragged}, then {@link #released} (or {@link #cancel} when the gesture is
 * interrupted, e.g. by undo or Escape). Panning with the middle button and zooming with the wheel
 * are the view's own and work with every tool.
 */
public abstract class Tool {
    /** Screen pixels the pointer must move before a press becomes a drag. */
    public static final double DRAG_THRESHOLD = 3;

    private final double[] tuv = new double[3];

    /** A short stable name ("move", "rotate-ccw"), for tests and settings. */
    public abstract String id();

    /** The name shown to users. */
    public abstract String label();

    /** One line telling the user what the tool does now, for the status bar. */
    public abstract String hint(ToolContext c);

    /** The mode the tool works in (it switches the model to it when chosen), or null to keep the current one. */
    public Mode mode() {
        return null;
    }

    /** The cursor over a point when no button is held. */
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return CursorKind.DEFAULT;
    }

    /** The radius of the circle the view shows under the pointer (a brush), screen pixels; 0 for none. */
    public double brushRadiusPx() {
        return 0;
    }

    /**
     * What the status bar says about the picture under the mouse with this tool, at picture point
     * (x, y) in picture pixels (the body part there, say), or null for nothing (the default).
     */
    public String pointerNote(ToolContext c, double x, double y) {
        return null;
    }

    /** The cursor while dragging. */
    public CursorKind dragCursor() {
        return CursorKind.DEFAULT;
    }

    public abstract void pressed(ToolContext c, Pointer p);

    public abstract void dragged(ToolContext c, Pointer p);

    public abstract void released(ToolContext c, Pointer p);

    /** Abandons a gesture under way; the default cancels the model's drag. */
    public void cancel(ToolContext c) {
        c.model().gestures().cancelGesture();
    }

    /** The bone under the pointer (a control point counts as its primary bone), or -1. */
    protected static int boneUnder(ToolContext c, Pointer p) {
        org.posegen.picking.Picker.Hit h = c.pick(p.x(), p.y());
        return switch (h.kind) {
            case BONE -> h.index;
            case CONTROL_POINT -> c.model().joints().primaryBone(h.index);
            default -> -1;
        };
    }

    /**
     * The bone under the pointer, else (in pose mode, bound) the bone that moves the picture there
     * most, so the picture itself can be grabbed; else -1.
     */
    protected final int boneOrPictureUnder(ToolContext c, Pointer p) {
        int picked = boneUnder(c, p);
        if (picked >= 0) {
            return picked;
        }
        RiggedCharacter ch = c.model().character();
        if (ch == null || c.model().mode() != Mode.POSE) {
            return -1;
        }
        CanvasMesh mesh = ch.mesh();
        int t = RayTriangle.lastHit(c.ray(p.x(), p.y()), ch.positions(), 0f, mesh.triangles(), tuv);
        if (t < 0) {
            return -1;
        }
        // The corner with the largest barycentric weight is the nearest.
        double wa = 1 - tuv[1] - tuv[2], wb = tuv[1], wc = tuv[2];
        int corner = wa >= wb && wa >= wc ? 0 : (wb >= wc ? 1 : 2);
        int v = mesh.triangles()[3 * t + corner];
        return ch.weights().dominantBone(v);
    }

    /** Whether the pointer moved far enough from (x0, y0) to count as a drag. */
    protected static boolean beyondThreshold(double x0, double y0, Pointer p) {
        double dx = p.x() - x0, dy = p.y() - y0;
        return dx * dx + dy * dy > DRAG_THRESHOLD * DRAG_THRESHOLD;
    }
}
