package org.posegen.editor;

/** Told about changes to an {@link EditorModel}, on the model's thread. */
@FunctionalInterface
public interface ModelListener {
    void modelChanged(Change change);
}
