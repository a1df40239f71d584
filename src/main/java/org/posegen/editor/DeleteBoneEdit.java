package org.posegen.editor;

/** A bone deleted; its children re-attached to its parent. */
final class DeleteBoneEdit extends RigChangeEdit {
    private final String bone;

    DeleteBoneEdit(EditorModel model, String bone, RigState before, RigState after) {
        super(model, before, after);
        this.bone = bone;
    }

    @Override
    String name() {
        return "Delete bone " + bone;
    }
}
