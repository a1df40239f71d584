package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.util.Set;
import java.util.concurrent.Executor;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentPart;
import org.posegen.editor.document.Mode;
import org.posegen.editor.document.PartKey;
import org.posegen.editor.edit.PartLabelsEdit;
import org.posegen.editor.edit.PartsOnEdit;
import org.posegen.parts.PartBrush;
import org.posegen.parts.PartCut;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartRelabel;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;

/**
 * The session's body parts (issue "Body parts"): the part map in use (the automatic one of the
 * document's picture and rig, or the one edited by hand that the document keeps), the character cut
 * along it, the "tinted parts" display, and the part brush and cut tool, each stroke one
 * {@link PartLabelsEdit}.
 *
 * <p>The automatic map and the parted character are made in the background by a {@link
 * PartCutter} whenever the parts are on and what they derive from changed (picture, rig, settings,
 * edited labels, the binding's weights): meanwhile {@link #cutting()} is true, the view keeps
 * showing the last parted character while it is of the same picture and rig (else the one canvas),
 * and {@link #map()} is null until the automatic map of the picture and rig is known. A character
 * cut lately for the same inputs (an undo or redo of a part edit, of the parts setting or of the
 * weights) is shown at once instead of being cut again. A result made
 * for an older state of the document is never installed; a failure becomes the session's notice.
 * Reached through {@link EditorSession#parts()}; confined to the editor's thread like the session.
 */
public final class BodyParts implements AutoCloseable {
    /** How long painting weights rests before the parts are cut again with the new weights. */
    static final long PAINT_DELAY_MILLIS = 300;

    /** What the parts derive from, as it was when a cut was requested or made. */
    private record Inputs(PartKey key, double sigma, int revision, RiggedCharacter character) {
    }

    private final EditorSession session;
    private final PartCutter cutter;
    private boolean listening;
    private int revision; // grows when the document's parts, picture, rig, settings or weights change
    private boolean painted; // the last change was a weight brush dab: wait a moment before cutting
    private PartMap map;
    private PartMap mapAuto;
    private short[] mapLabels;
    private PartedCharacter parted;
    private Inputs partedFor;
    private Inputs current;
    private Inputs requested;
    private Inputs failedFor;
    private String failure;
    private boolean tinted;
    private short[] work; // a brush stroke's labels while it is drawn
    private int strokePart = -1;
    private final TintedPicture tint = new TintedPicture();
    private BufferedImage tintedPicture;
    private boolean tintStale;

    BodyParts(EditorSession session, Executor editorThread) {
        this.session = session;
        this.cutter = new PartCutter(editorThread);
    }

    /** The session's document, heard from the first use on (nothing is derived before). */
    private Document doc() {
        if (!listening) {
            session.document().addListener(this::documentChanged);
            session.addListener(changes -> {
                if (changes.contains(Change.WEIGHTS)) { // a new binding, or painting in place
                    painted = session.inGesture();
                    revision++;
                }
            });
            listening = true;
        }
        return session.document();
    }

    private void documentChanged(Set<DocumentPart> parts) {
        if (parts.contains(DocumentPart.PARTS) || parts.contains(DocumentPart.PICTURE) || parts.contains(DocumentPart.RIG)
                || parts.contains(DocumentPart.SETTINGS) || parts.contains(DocumentPart.WEIGHTS)) {
            revision++;
            painted = false;
            map = null;
            changed();
        }
        if (!doc().partsOn()) {
            cutter.cancel();
            requested = null;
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

    // ------------------------------------------------------------------ cutting in the background

    /** The inputs as they are now (made again only when they changed: the view asks every frame). */
    private Inputs now() {
        Document d = doc();
        RiggedCharacter c = session.character();
        if (current == null || current.revision() != revision || current.character() != c) {
            current = new Inputs(d.partKey(), d.settings().effectiveSigma(d.mesh()), revision, c);
        }
        return current;
    }

    /**
     * True while the parts are being cut in the background for the document as it is now (the status
     * bar says so). Asks for the cut when it is needed and not asked for yet.
     */
    public boolean cutting() {
        ensure();
        return cutter.isBusy();
    }

    /** Why the parts of the document as it is now could not be cut, or null. */
    public String failure() {
        return failedFor != null && failedFor.equals(now()) ? failure : null;
    }

    /** Milliseconds the last cut took in the background, or -1. */
    public long lastMillis() {
        return cutter.lastMillis();
    }

    /** Requests the map and, when bound, the parted character for the present inputs unless they are at hand or asked for. */
    private void ensure() {
        if (!doc().partsOn()) {
            return;
        }
        Inputs in = now();
        boolean mapKnown = cutter.cachedMap(in.key(), in.sigma()) != null;
        boolean partedKnown = in.character() == null || in.equals(partedFor);
        if (mapKnown && partedKnown || in.equals(requested) || in.equals(failedFor)) {
            return;
        }
        Document d = doc();
        short[] edited = d.partLabels(in.key());
        RiggedCharacter c = in.character();
        PartCutter.Job job = new PartCutter.Job(in.key(), in.sigma(), edited == null ? null : edited.clone(),
                c == null ? null : c.settings(), c == null ? null : c.mesh(), c == null ? null : c.weights().copy());
        PartCutter.Result known = cutter.cachedCut(job);
        if (known != null) { // cut before for the same inputs (an undo, a redo): shown at once
            cutter.cancel();
            requested = null;
            parted = known.parted();
            partedFor = in;
            changed();
            return;
        }
        requested = in;
        cutter.request(job, painted ? PAINT_DELAY_MILLIS : 0, r -> installed(in, r), e -> failed(in, e));
        session.fire(Change.PARTS);
    }

    /** How many parted characters have been cut in the background (for tests: an undo cuts none). */
    int cutsMade() {
        return cutter.cutsMade();
    }

    /** How many automatic part maps have been computed (for tests). */
    int mapsMade() {
        return cutter.mapsMade();
    }

    private void installed(Inputs in, PartCutter.Result r) {
        requested = null; // the cutter hands over only the result of the latest request
        if (in.equals(now())) {
            if (r.parted() != null) {
                parted = r.parted();
                partedFor = in;
            }
            changed();
        }
        session.batch(() -> {
            ensure(); // the document moved on meanwhile: cut it as it is now
            session.fire(Change.PARTS);
            session.fire(Change.POSE);
        });
    }

    private void failed(Inputs in, RuntimeException e) {
        if (in.equals(requested)) {
            requested = null;
        }
        if (in.equals(now())) {
            failedFor = in;
            failure = e.getMessage() != null ? e.getMessage() : e.toString();
            session.batch(() -> {
                session.notice("Body parts could not be cut: " + failure);
                session.fire(Change.DOCUMENT);
                session.fire(Change.PARTS);
            });
        } else {
            session.batch(() -> {
                ensure();
                session.fire(Change.PARTS);
            });
        }
    }

    // ------------------------------------------------------------------ what is shown

    /**
     * The part map in use: the document's edited one for its picture and rig, else the automatic
     * one; null while the automatic map is being made (or the parts are off and it was never made).
     */
    public PartMap map() {
        if (map != null) {
            return map;
        }
        Inputs in = now();
        PartMap auto = in.equals(failedFor) ? null : cutter.cachedMap(in.key(), in.sigma());
        if (auto == null) {
            ensure();
            return null;
        }
        try {
            return derive(auto);
        } catch (IllegalArgumentException e) { // edited labels that do not fit the map
            failed(in, e);
            return null;
        }
    }

    /** The part map in use, made on this thread if it is not at hand (saving, export, tests). */
    public PartMap mapNow() {
        PartMap m = map();
        if (m != null) {
            return m;
        }
        Inputs in = now();
        return derive(cutter.mapNow(in.key(), in.sigma()));
    }

    private PartMap derive(PartMap auto) {
        short[] edited = doc().partLabels(doc().partKey());
        if (map == null || mapAuto != auto || mapLabels != edited) {
            map = edited == null ? auto : auto.relabelled(edited);
            mapAuto = auto;
            mapLabels = edited;
        }
        return map;
    }

    /**
     * The bound character cut into parts as the view shows it in pose mode: the one cut for the
     * document as it is now, or while that is being cut the last one of the same picture and rig;
     * null when the parts are off, the document is unbound, in fit mode (which shows the rest
     * picture whole), or while the first cut of this picture and rig is made.
     */
    public PartedCharacter shown() {
        RiggedCharacter c = session.character();
        if (!doc().partsOn() || c == null || session.mode() != Mode.POSE) {
            return null;
        }
        ensure();
        return parted != null && partedFor.key().equals(doc().partKey()) ? parted : null;
    }

    /** Moves the parts of {@link #shown()} to the pose the session's character shows, if any. Does not allocate. */
    public void deformShown() {
        PartedCharacter pc = shown();
        if (pc != null) {
            deform(pc);
        }
    }

    /**
     * Moves parts cut for this document's rig (those {@link #shown()} now or shown before, of the
     * same rig) to the pose the session's character shows. Does nothing while unbound. Does not allocate.
     */
    public void deform(PartedCharacter pc) {
        RiggedCharacter own = pc.character(), c = session.character();
        if (c == null || own.rig().boneCount() != c.rig().boneCount()) {
            return;
        }
        if (own.settings().blend() != c.settings().blend()) {
            own.setBlendMode(c.settings().blend());
        }
        own.skeleton().set(c.skeleton());
        pc.deform();
    }

    /**
     * The rest picture tinted by part, the lines between parts in white (during a brush stroke, by
     * the stroke's labels) when the parts are on, tinted and not {@link #shown()} cut, else null
     * (the plain picture, also while the map is made).
     */
    public BufferedImage tintedPicture() {
        if (!doc().partsOn() || !tinted || shown() != null) {
            return null;
        }
        PartMap m = map();
        if (m == null) {
            return null;
        }
        if (tintStale || tintedPicture == null) {
            tintedPicture = tint.of(doc().picture(), work != null ? work : m.labels());
            tintStale = false;
        }
        return tintedPicture;
    }

    /** Grows whenever the pixels of {@link #tintedPicture()} changed (it is the same image, brought up to date in place). */
    public int tintedVersion() {
        return tint.version();
    }

    /** The part of the picture's pixel under (x, y) in picture pixels, or -1 (also while the map is made). */
    public int partAt(double x, double y) {
        PartMap m = map();
        if (m == null) {
            return -1;
        }
        int px = (int) Math.floor(x), py = (int) Math.floor(y);
        if (px < 0 || py < 0 || px >= m.width() || py >= m.height()) {
            return -1;
        }
        return (work != null ? work[py * m.width() + px] : m.partAt(px, py));
    }

    // ------------------------------------------------------------------ the part brush and the cut tool

    /**
     * Starts a part brush stroke giving pixels to {@code part}.
     *
     * @throws IllegalStateException while the map is being made ({@link #map()} is null)
     */
    public void beginBrush(int part) {
        PartMap m = requireMap();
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
        PartMap m = map();
        if (work == null || m == null) {
            return;
        }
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
        if (m != null) { // else the document changed under the stroke: drop it
            commit(PartRelabel.between(m.labels(), done), "Move pixels to " + m.groups().name(strokePart));
        }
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
     * @return whether any pixel changed part (when none did, the session's notice says why)
     * @throws IllegalStateException while the map is being made ({@link #map()} is null)
     */
    public boolean cut(float[] stroke, double radius) {
        PartMap m = requireMap();
        short[] labels = m.labels().clone();
        if (PartCut.cut(labels, m.width(), m.height(), m.partCount(), stroke, radius) == 0) {
            session.notice("Cut parts: nothing to cut there, the line must cross where two parts meet");
            return false;
        }
        PartRelabel r = PartRelabel.between(m.labels(), labels);
        int[] two = r.partsInvolved();
        commit(r, "Cut " + m.groups().name(two[0]) + " from " + m.groups().name(two[two.length - 1]));
        return true;
    }

    private PartMap requireMap() {
        PartMap m = map();
        if (m == null) {
            throw new IllegalStateException("the body parts are being cut; the part map is not ready yet");
        }
        return m;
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
        tintStale = true;
    }

    /** Stops the background cutting. */
    @Override
    public void close() {
        cutter.close();
    }
}
