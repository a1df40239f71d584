package org.posegen.editor;

/** A bone's skinning reach or draw order changed; the bones do not move, so the mode stays. */
final class BonePropertyEdit extends ModelEdit {
    private final RigState before;
    private final RigState after;
    private final String label;

    BonePropertyEdit(EditorModel model, String label, RigState before, RigState after) {
        super(model);
        this.before = before;
        this.after = after;
        this.label = label;
    }

    @Override
    void apply(boolean toAfter) {
        model.restoreRig(toAfter ? after : before, null);
    }

    @Override
    String name() {
        return label;
    }
}
