package org.posegen.editor;

import java.util.Locale;

/** A bone dragged by its middle: moved with its whole subtree. */
final class MoveBoneEdit extends RigChangeEdit {
    private final String bone;
    private final double dx;
    private final double dy;

    MoveBoneEdit(EditorModel model, String bone, double dx, double dy, RigState before, RigState after) {
        super(model, before, after);
        this.bone = bone;
        this.dx = dx;
        this.dy = dy;
    }

    @Override
    String name() {
        return String.format(Locale.ROOT, "Move bone %s by (%.0f, %.0f) px", bone, dx, dy);
    }
}
