package org.posegen.editor;

/** A change of the rest skeleton (fitting): before and after rig, pose and selection; shown in fit mode. */
abstract class RigChangeEdit extends ModelEdit {
    final RigState before;
    final RigState after;

    RigChangeEdit(EditorModel model, RigState before, RigState after) {
        super(model);
        this.before = before;
        this.after = after;
    }

    @Override
    void apply(boolean toAfter) {
        model.restoreRig(toAfter ? after : before, Mode.FIT);
    }
}
