package org.posegen.editor;

/** Another rig put in place of the current one (loaded from a file, or the biped placed again). */
final class ReplaceRigEdit extends RigChangeEdit {
    private final String label;

    ReplaceRigEdit(EditorModel model, String label, RigState before, RigState after) {
        super(model, before, after);
        this.label = label;
    }

    @Override
    String name() {
        return label;
    }
}
