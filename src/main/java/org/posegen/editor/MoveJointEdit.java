package org.posegen.editor;

/** A control point dragged: every bone end at that joint moved with it. */
final class MoveJointEdit extends RigChangeEdit {
    private final String joint;

    MoveJointEdit(EditorModel model, String joint, RigState before, RigState after) {
        super(model, before, after);
        this.joint = joint;
    }

    @Override
    String name() {
        return "Move joint (" + joint + ")";
    }
}
