package org.posegen.editor.edit;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.PartKey;
import org.posegen.parts.PartRelabel;

/**
 * One change of the part map by hand (a part brush stroke, a cut): the pixels that change part. The
 * first change of a document's map for a key also keeps the map it started from (the automatic
 * one), which becomes the edited map; its undo forgets the edited map again.
 */
public final class PartLabelsEdit extends DocumentEdit {
    private final PartKey key;
    private final short[] start;
    private final PartRelabel change;
    private final String label;

    /**
     * @param start  the labels the change was made on when the document has no edited map for
     *               {@code key} yet (copied), else null
     * @param change the pixels that change part
     */
    public PartLabelsEdit(Document document, PartKey key, short[] start, PartRelabel change, String label) {
        super(document);
        if ((start == null) == (document.partLabels(key) == null)) {
            throw new IllegalArgumentException(start == null ? "the document has no edited part map to change"
                    : "the document already has an edited part map");
        }
        this.key = key;
        this.start = start == null ? null : start.clone();
        this.change = change;
        this.label = label;
    }

    @Override
    protected void apply(boolean after) {
        if (start == null) {
            document.relabel(key, change, after);
        } else if (after) {
            short[] labels = start.clone();
            change.apply(labels, true);
            document.setPartLabels(key, labels);
        } else {
            document.setPartLabels(key, null);
        }
    }

    @Override
    public String name() {
        return label;
    }
}
