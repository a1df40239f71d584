package org.posegen.editor;

/**
 * A change of the rig: before and after rig, pose and selection. Shown in fit mode unless made with
 * no mode, for changes that do not move the bones and so keep the current mode.
 */
abstract class RigChangeEdit extends ModelEdit {
    final RigState before;
    final RigState after;
    private final Mode mode;

    /** A change of the rest skeleton (fitting), shown in fit mode. */
    RigChangeEdit(EditorModel model, RigState before, RigState after) {
        this(model, before, after, Mode.FIT);
    }

    /** @param mode the mode to show the change in, or null to keep the current one */
    RigChangeEdit(EditorModel model, RigState before, RigState after, Mode mode) {
        super(model);
        this.before = before;
        this.after = after;
        this.mode = mode;
    }

    @Override
    void apply(boolean toAfter) {
        model.restoreRig(toAfter ? after : before, mode);
    }
}
