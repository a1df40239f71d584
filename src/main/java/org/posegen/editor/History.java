package org.posegen.editor;

import javax.swing.undo.UndoManager;
import javax.swing.undo.UndoableEdit;

import org.posegen.editor.edit.RotateBoneEdit;

/**
 * The undo history of one document: an {@link UndoManager} that tells which edit is next to undo
 * and remembers the saved state, also when the limit drops the oldest edits.
 */
final class History extends UndoManager {
    /** Edits kept before the oldest are dropped. */
    static final int LIMIT = 500;
    /** A save point no state of the history can reach any more. */
    private static final UndoableEdit UNREACHABLE = new javax.swing.undo.AbstractUndoableEdit();

    /** The edit {@link #current()} returns in the saved state (null: nothing to undo), or {@link #UNREACHABLE}. */
    private UndoableEdit savePoint;

    History() {
        setLimit(LIMIT);
    }

    /** The edit {@link #undo()} would undo, or null when there is none: identifies the document state. */
    UndoableEdit current() {
        return editToBeUndone();
    }

    /** The edit {@link #redo()} would redo, or null. */
    UndoableEdit next() {
        return editToBeRedone();
    }

    /** Remembers the present state as the saved one; the edit that led to it takes no more merges. */
    void markSaved() {
        savePoint = current();
        if (savePoint instanceof RotateBoneEdit r) {
            r.seal();
        }
    }

    /** Remembers the present state as the saved one, or (not {@code clean}) that no state of the history is. */
    void markSaved(boolean clean) {
        if (clean) {
            markSaved();
        } else {
            savePoint = UNREACHABLE;
        }
    }

    /** True in the saved state. */
    boolean atSavePoint() {
        return current() == savePoint;
    }

    /**
     * When the oldest edits are dropped, "nothing left to undo" no longer means the state they
     * started from: a save point there, or among the dropped, moves or becomes unreachable.
     */
    @Override
    protected void trimEdits(int from, int to) {
        if (from == 0 && from <= to && to < edits.size() && edits.get(to).canUndo()) { // the oldest done edits, not a redo branch
            int saved = savePoint == null ? -1 : edits.indexOf(savePoint);
            if (savePoint == null) {
                savePoint = UNREACHABLE;
            } else if (saved == to) {
                savePoint = null; // the saved state is now the oldest one left
            } else if (saved >= 0 && saved < to) {
                savePoint = UNREACHABLE;
            }
        }
        super.trimEdits(from, to);
    }
}
