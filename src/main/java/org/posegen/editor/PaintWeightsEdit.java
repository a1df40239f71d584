package org.posegen.editor;

import org.posegen.skinning.WeightEdit;

/** One brush stroke on the weight map (all its dabs): the changed rows before and after. */
final class PaintWeightsEdit extends ModelEdit {
    private final Binder.Key key;
    private final WeightEdit stroke;
    private final String label;

    PaintWeightsEdit(EditorModel model, Binder.Key key, WeightEdit stroke, String label) {
        super(model);
        this.key = key;
        this.stroke = stroke;
        this.label = label;
    }

    @Override
    void apply(boolean after) {
        model.restorePaint(key, stroke, after);
    }

    @Override
    String name() {
        return label;
    }
}
