package org.posegen.editor.edit;

import java.util.Locale;

import org.posegen.editor.document.Document;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/** Auto skinning with other settings (method, sigma, blending); the weights follow from them. */
public final class SkinningEdit extends DocumentEdit {
    private final BindSettings before;
    private final BindSettings after;
    private final double sigmaShown;

    /** Replaces the document's present settings by {@code after}. */
    public SkinningEdit(Document document, BindSettings after) {
        super(document);
        this.before = document.settings();
        this.after = after;
        this.sigmaShown = after.effectiveSigma(document.mesh());
    }

    @Override
    protected void apply(boolean toAfter) {
        document.setSettings(toAfter ? after : before);
    }

    @Override
    public String name() {
        if (after.method() == SkinningMethod.BINARY) {
            return "Auto skinning (binary" + blend() + ")";
        }
        return String.format(Locale.ROOT, "Auto skinning (%s, sigma %.1f px%s)", after.method().id(), sigmaShown, blend());
    }

    private String blend() {
        return after.blend() == BlendMode.LINEAR ? "" : ", " + after.blend().id() + " blending";
    }
}
