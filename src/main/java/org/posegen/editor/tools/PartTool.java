package org.posegen.editor.tools;

import org.posegen.editor.BodyParts;
import org.posegen.editor.document.Mode;
import org.posegen.parts.PartMap;

/**
 * What the two body-part tools share ({@link PartBrushTool}, {@link PartCutTool}): they work on the
 * rest picture (fit mode), within a radius in screen pixels shown as a circle, with the hand cursor
 * over a part (the wait cursor while the parts are cut), name the part under the mouse for the status
 * bar, and say so in their hint when the body parts are off or still being cut (they then do nothing).
 */
public abstract class PartTool extends Tool {
    /** The smallest and largest radius, screen pixels. */
    public static final double MIN_RADIUS_PX = 2, MAX_RADIUS_PX = 200;

    /** The radius, screen pixels. */
    protected double radiusPx;

    PartTool(double radiusPx) {
        this.radiusPx = radiusPx;
    }

    @Override
    public final double brushRadiusPx() {
        return radiusPx;
    }

    /** Sets the radius in screen pixels, kept within {@link #MIN_RADIUS_PX} .. {@link #MAX_RADIUS_PX}. */
    public final void setRadiusPx(double r) {
        if (!(r > 0) || Double.isInfinite(r)) {
            throw new IllegalArgumentException("brush radius must be positive, got " + r);
        }
        radiusPx = Math.max(MIN_RADIUS_PX, Math.min(MAX_RADIUS_PX, r));
    }

    @Override
    public final Mode mode() {
        return Mode.FIT;
    }

    @Override
    public final String hint(ToolContext c) {
        if (!c.model().parts().on()) {
            return label() + ": the body parts are off (Skinning ▸ Body Parts turns them on)";
        }
        if (c.model().parts().map() == null) {
            return label() + ": cutting body parts…";
        }
        return label() + ": " + howTo();
    }

    /** The part under the mouse, by its bones' names ("Part here: lower_arm_l + hand_l"), while the parts are on. */
    @Override
    public final String pointerNote(ToolContext c, double x, double y) {
        BodyParts parts = c.model().parts();
        if (!parts.on()) {
            return null;
        }
        PartMap m = parts.map();
        int p = parts.partAt(x, y);
        if (m == null || p < 0) {
            return m == null ? "Part here: – (cutting…)" : "Part here: – (no picture)";
        }
        return "Part here: " + m.groups().name(p).replace("+", " + ");
    }

    /** The hint's text while the parts are on, after the label. */
    protected abstract String howTo();

    /** The hand over a part, the wait cursor while the parts are being cut, else the arrow. */
    @Override
    public final CursorKind hoverCursor(ToolContext c, Pointer p) {
        BodyParts parts = c.model().parts();
        if (!parts.on()) {
            return CursorKind.DEFAULT;
        }
        if (parts.map() == null) {
            return CursorKind.WAIT;
        }
        return parts.partAt(c.camera().toPictureX(p.x()), c.camera().toPictureY(p.y())) >= 0 ? CursorKind.HAND : CursorKind.DEFAULT;
    }

    @Override
    public final CursorKind dragCursor() {
        return CursorKind.HAND;
    }
}
