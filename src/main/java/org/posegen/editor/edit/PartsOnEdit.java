package org.posegen.editor.edit;

import org.posegen.editor.document.Document;

/** Turns the body parts on or off (the project setting). */
public final class PartsOnEdit extends DocumentEdit {
    private final boolean before;
    private final boolean after;

    /** Sets the parts to {@code on}; the document's present setting is the before state. */
    public PartsOnEdit(Document document, boolean on) {
        super(document);
        this.before = document.partsOn();
        this.after = on;
    }

    @Override
    protected void apply(boolean toAfter) {
        document.setPartsOn(toAfter ? after : before);
    }

    @Override
    public String name() {
        return after ? "Body parts on" : "Body parts off";
    }
}
