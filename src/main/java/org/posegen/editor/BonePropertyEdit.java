package org.posegen.editor;

/** A bone renamed, or its skinning reach or draw order changed; the bones do not move, so the mode stays. */
final class BonePropertyEdit extends RigChangeEdit {
    private final String label;

    BonePropertyEdit(EditorModel model, String label, RigState before, RigState after) {
        super(model, before, after, null);
        this.label = label;
    }

    @Override
    String name() {
        return label;
    }
}
