package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.util.Set;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentPart;
import org.posegen.editor.document.Mode;
import org.posegen.editor.document.PartKey;
import org.posegen.editor.edit.PartLabelsEdit;
import org.posegen.editor.edit.PartsOnEdit;
import org.posegen.parts.PartBrush;
import org.posegen.parts.PartCut;
import org.posegen.parts.PartGroups;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartMapImage;
import org.posegen.parts.PartMapper;
import org.posegen.parts.PartRelabel;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;

/**
 * The session's body parts (issue "Body parts"): the part map in use (the automatic one of the
 * document's picture and rig, or the one edited by hand that the document keeps), the character cut
 * along it, the "tinted parts" display, and the part brush and cut tool, each stroke one
 * {@link PartLabelsEdit}. The map and the parted character are derived when first asked for after a
 * change (on the calling thread: about half a second for a 700 px picture, a second and a half with
 * the parted character) and kept until the document changes. Reached through {@link
 * EditorSession#parts()}; confined to the editor's thread like the session.
 */
public final class BodyParts {
    private final EditorSession session;
    private boolean listening;
    private PartMap autoMap;
    private PartKey autoKey;
    private double autoSigma;
    private PartMap map;
    private short[] mapLabels;
    private PartedCharacter parted;
    private Object partedWeights;
    private boolean tinted;
    private short[] work; // a brush stroke's labels while it is drawn
    private int strokePart = -1;
    private BufferedImage tintedPicture;
    private BufferedImage[] tintedTextures;
    private int revision;

    BodyParts(EditorSession session) {
        this.session = session;
    }

    /** The session's document, heard from the first use on (nothing is derived before). */
    private Document doc() {
        if (!listening) {
            session.document().addListener(this::documentChanged);
            listening = true;
        }
        return session.document();
    }

    private void documentChanged(Set<DocumentPart> parts) {
        if (parts.contains(DocumentPart.PARTS) || parts.contains(DocumentPart.PICTURE) || parts.contains(DocumentPart.RIG)
                || parts.contains(DocumentPart.SETTINGS)) {
            map = null;
            changed();
        }
        if (parts.contains(DocumentPart.WEIGHTS)) {
            parted = null; // painted weights: the parts take the character's weights when cut
        }
    }

    /** Whether the document has its parts on. */
    public boolean on() {
        return doc().partsOn();
    }

    /** Turns the parts on or off, as one edit. */
    public void setOn(boolean on) {
        if (on != doc().partsOn()) {
            session.perform(new PartsOnEdit(doc(), on));
        }
    }

    /** Whether the parts are shown tinted, each in its own colour. A view setting, not an edit. */
    public boolean tinted() {
        return tinted;
    }

    public void setTinted(boolean t) {
        if (t != tinted) {
            tinted = t;
            changed();
            session.fire(Change.POSE);
        }
    }

    /** Grows by one whenever what the parts show changed (the view uploads again). */
    public int revision() {
        return revision;
    }

    /** The part map in use: the document's edited one for its picture and rig, else the automatic one. */
    public PartMap map() {
        short[] edited = doc().partLabels(doc().partKey());
        if (map != null && mapLabels == edited) {
            return map;
        }
        PartKey key = doc().partKey();
        double sigma = doc().settings().effectiveSigma(doc().mesh());
        if (autoMap == null || !key.equals(autoKey) || sigma != autoSigma) {
            BufferedImage p = doc().picture();
            int w = p.getWidth(), h = p.getHeight();
            autoMap = PartMapper.compute(p.getRGB(0, 0, w, h, null, 0, w), w, h, PartGroups.of(doc().rig()), sigma);
            autoKey = key;
            autoSigma = sigma;
        }
        map = edited == null ? autoMap : autoMap.relabelled(edited);
        mapLabels = edited;
        return map;
    }

    /**
     * The bound character cut along {@link #map()}, or null when the parts are off, the document is
     * unbound, or in fit mode (which shows the rest picture whole).
     */
    public PartedCharacter shown() {
        RiggedCharacter c = session.character();
        if (!doc().partsOn() || c == null || session.mode() != Mode.POSE) {
            return null;
        }
        PartMap m = map();
        if (parted == null || parted.character() != c || parted.map() != m || partedWeights != c.weights()) {
            parted = PartedCharacter.of(c, m);
            partedWeights = c.weights();
            tintedTextures = null;
            revision++;
        }
        return parted;
    }

    /** Part p's texture as the view shows it: tinted when {@link #tinted()}. */
    public BufferedImage texture(int p) {
        PartedCharacter pc = shown();
        if (pc == null || !tinted) {
            return pc == null ? null : pc.texture(p);
        }
        if (tintedTextures == null || tintedTextures.length != pc.partCount()) {
            tintedTextures = new BufferedImage[pc.partCount()];
        }
        if (tintedTextures[p] == null) {
            tintedTextures[p] = image(PartMapImage.tint(pixels(pc.texture(p)), null, p), pc.texture(p));
        }
        return tintedTextures[p];
    }

    /**
     * The rest picture tinted by part (during a brush stroke, by the stroke's labels) when the parts
     * are on, tinted and not {@link #shown()} cut, else null (the plain picture).
     */
    public BufferedImage tintedPicture() {
        if (!doc().partsOn() || !tinted || shown() != null) {
            return null;
        }
        if (tintedPicture == null) {
            BufferedImage p = doc().picture();
            tintedPicture = image(PartMapImage.tint(pixels(p), work != null ? work : map().labels(), 0), p);
        }
        return tintedPicture;
    }

    /** The part of the picture's pixel under (x, y) in picture pixels, or -1. */
    public int partAt(double x, double y) {
        PartMap m = map();
        int px = (int) Math.floor(x), py = (int) Math.floor(y);
        if (px < 0 || py < 0 || px >= m.width() || py >= m.height()) {
            return -1;
        }
        return (work != null ? work[py * m.width() + px] : m.partAt(px, py));
    }

    // ------------------------------------------------------------------ the part brush and the cut tool

    /** Starts a part brush stroke giving pixels to {@code part}. */
    public void beginBrush(int part) {
        PartMap m = map();
        if (part < 0 || part >= m.partCount()) {
            throw new IllegalArgumentException("no part " + part + " (the map has " + m.partCount() + ")");
        }
        work = m.labels().clone();
        strokePart = part;
    }

    public boolean brushing() {
        return work != null;
    }

    /** One dab of the stroke at (x, y), radius in picture pixels; shown at once when tinted. */
    public void brushDab(double x, double y, double radius) {
        if (work == null) {
            return;
        }
        PartMap m = map();
        if (PartBrush.dab(work, m.width(), m.height(), x, y, radius, strokePart) > 0) {
            changed();
            session.fire(Change.POSE);
        }
    }

    /** Ends the stroke: one edit when it moved any pixel. */
    public void endBrush() {
        if (work == null) {
            return;
        }
        short[] done = work;
        work = null;
        PartMap m = map();
        commit(PartRelabel.between(m.labels(), done), "Move pixels to " + m.groups().name(strokePart));
        changed();
    }

    /** Abandons the stroke. */
    public void cancelBrush() {
        if (work != null) {
            work = null;
            changed();
            session.fire(Change.POSE);
        }
    }

    /**
     * Cuts between the two parts along a stroke (picture pixels, x y per point), as one edit.
     *
     * @return whether any pixel changed part
     */
    public boolean cut(float[] stroke, double radius) {
        PartMap m = map();
        short[] labels = m.labels().clone();
        if (PartCut.cut(labels, m.width(), m.height(), m.partCount(), stroke, radius) == 0) {
            return false;
        }
        PartRelabel r = PartRelabel.between(m.labels(), labels);
        int[] two = r.partsInvolved();
        commit(r, "Cut " + m.groups().name(two[0]) + " from " + m.groups().name(two[two.length - 1]));
        return true;
    }

    private void commit(PartRelabel r, String name) {
        if (r.isEmpty()) {
            return;
        }
        PartKey key = doc().partKey();
        short[] start = doc().partLabels(key) == null ? map().labels() : null;
        session.perform(new PartLabelsEdit(doc(), key, start, r, name));
    }

    private void changed() {
        tintedPicture = null;
        revision++;
    }

    private static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }

    private static BufferedImage image(int[] argb, BufferedImage like) {
        BufferedImage out = new BufferedImage(like.getWidth(), like.getHeight(), BufferedImage.TYPE_INT_ARGB);
        out.setRGB(0, 0, like.getWidth(), like.getHeight(), argb, 0, like.getWidth());
        return out;
    }
}
