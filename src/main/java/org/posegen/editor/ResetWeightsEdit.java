package org.posegen.editor;

import org.posegen.skinning.Weights;

/** Painted weights dropped in favour of computed ones (auto skinning again with the same settings). */
final class ResetWeightsEdit extends ModelEdit {
    private final Binder.Key key;
    private final Weights painted;

    ResetWeightsEdit(EditorModel model, Binder.Key key, Weights painted) {
        super(model);
        this.key = key;
        this.painted = painted;
    }

    @Override
    void apply(boolean after) {
        model.restorePainted(key, after ? null : painted);
    }

    @Override
    String name() {
        return "Auto skinning (discard painted weights)";
    }
}
