package org.posegen.editor;

/** A bone renamed. Keeps the mode, since the bones do not move. */
final class RenameBoneEdit extends ModelEdit {
    private final RigState before;
    private final RigState after;
    private final String from;
    private final String to;

    RenameBoneEdit(EditorModel model, String from, String to, RigState before, RigState after) {
        super(model);
        this.before = before;
        this.after = after;
        this.from = from;
        this.to = to;
    }

    @Override
    void apply(boolean toAfter) {
        model.restoreRig(toAfter ? after : before, null);
    }

    @Override
    String name() {
        return "Rename bone " + from + " to " + to;
    }
}
