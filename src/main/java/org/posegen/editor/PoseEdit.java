package org.posegen.editor;

/** The whole pose replaced: a stored pose loaded, or the rest pose restored. */
final class PoseEdit extends ModelEdit {
    private final String label;
    private final double[] before;
    private final double[] after;

    PoseEdit(EditorModel model, String label, double[] before, double[] after) {
        super(model);
        this.label = label;
        this.before = before.clone();
        this.after = after.clone();
    }

    @Override
    void apply(boolean toAfter) {
        model.restoreRotations(toAfter ? after : before, -2);
    }

    @Override
    String name() {
        return label;
    }
}
