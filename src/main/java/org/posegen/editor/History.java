package org.posegen.editor;

import javax.swing.undo.UndoManager;
import javax.swing.undo.UndoableEdit;

/** The undo history of one document: an {@link UndoManager} that tells which edit is next to undo. */
final class History extends UndoManager {
    /** Edits kept before the oldest are dropped. */
    static final int LIMIT = 500;

    History() {
        setLimit(LIMIT);
    }

    /** The edit {@link #undo()} would undo, or null when there is none: identifies the document state. */
    UndoableEdit current() {
        return editToBeUndone();
    }
}
