package org.posegen.editor.edit;

import java.util.OptionalInt;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.document.Mode;

/**
 * A new picture put in, with the skeleton fitted to it or placed over its opaque area: imported
 * from a file, or the picture changed ({@link #changed}, its background removed); shown in fit
 * mode, nothing selected.
 */
public final class ImportPictureEdit extends DocumentEdit {
    private final DocumentState before;
    private final DocumentState after;
    private final Mode modeBefore;
    private final String label;

    /**
     * @param file       the picture's file name, for the edit's name
     * @param modeBefore the mode to go back to on undo
     */
    public ImportPictureEdit(Document document, String file, DocumentState after, Mode modeBefore) {
        this(document, after, modeBefore, "Import picture " + file);
    }

    private ImportPictureEdit(Document document, DocumentState after, Mode modeBefore, String label) {
        super(document);
        this.before = document.state();
        this.after = after;
        this.modeBefore = modeBefore;
        this.label = label;
    }

    /** The picture changed in place of the current one, named {@code label} ("Remove background"). */
    public static ImportPictureEdit changed(Document document, String label, DocumentState after, Mode modeBefore) {
        return new ImportPictureEdit(document, after, modeBefore, label);
    }

    @Override
    protected void apply(boolean toAfter) {
        document.install(toAfter ? after : before);
    }

    @Override
    public String name() {
        return label;
    }

    @Override
    public Mode mode(boolean toAfter) {
        return toAfter ? Mode.FIT : modeBefore;
    }

    @Override
    public OptionalInt selection(boolean toAfter) {
        return OptionalInt.of(-1);
    }
}
