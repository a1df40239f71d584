package org.posegen.editor;

/** A bone added as a child of another. */
final class AddBoneEdit extends RigChangeEdit {
    private final String bone;
    private final String parent;

    AddBoneEdit(EditorModel model, String bone, String parent, RigState before, RigState after) {
        super(model, before, after);
        this.bone = bone;
        this.parent = parent;
    }

    @Override
    String name() {
        return "Add bone " + bone + " to " + parent;
    }
}
