package org.posegen.editor;

/** A new picture imported, with the skeleton placed over its opaque area. */
final class ImportPictureEdit extends ModelEdit {
    private final DocumentState before;
    private final DocumentState after;
    private final Mode modeBefore;
    private final String file;

    ImportPictureEdit(EditorModel model, String file, DocumentState before, Mode modeBefore, DocumentState after) {
        super(model);
        this.before = before;
        this.modeBefore = modeBefore;
        this.after = after;
        this.file = file;
    }

    @Override
    void apply(boolean toAfter) {
        model.restoreDocument(toAfter ? after : before, toAfter ? Mode.FIT : modeBefore);
    }

    @Override
    String name() {
        return "Import picture " + file;
    }
}
