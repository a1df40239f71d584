package org.posegen.editor;

import java.util.Locale;

import javax.swing.undo.AbstractUndoableEdit;

/**
 * Base of every undoable change to an {@link EditorModel}: holds the before and after values and
 * writes one or the other back into the model. The presentation name is built from the data.
 */
abstract class ModelEdit extends AbstractUndoableEdit {
    protected final EditorModel model;

    ModelEdit(EditorModel model) {
        this.model = model;
    }

    /** Writes the state after the edit ({@code true}) or before it ({@code false}) into the model. */
    abstract void apply(boolean after);

    /** The name shown in the Edit menu, e.g. "Rotate upper_arm_l by 35°". */
    abstract String name();

    @Override
    public final String getPresentationName() {
        return name();
    }

    @Override
    public void undo() {
        super.undo();
        apply(false);
    }

    @Override
    public void redo() {
        super.redo();
        apply(true);
    }

    /** Degrees for a name: whole numbers without decimals, others with one. */
    static String degrees(double radians) {
        double d = Math.toDegrees(radians);
        double r = Math.round(d * 10) / 10.0;
        if (r == Math.rint(r)) {
            return String.format(Locale.ROOT, "%d°", (long) r);
        }
        return String.format(Locale.ROOT, "%.1f°", r);
    }
}
