package org.posegen.editor.document;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.WeakHashMap;
import java.util.concurrent.CopyOnWriteArrayList;

import org.posegen.animation.Timeline;
import org.posegen.mesh.AlphaMask;
import org.posegen.mesh.CanvasMesh;
import org.posegen.parts.PartRelabel;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.WeightEdit;
import org.posegen.skinning.Weights;

/**
 * The open document, the one thing undoable edits change: the picture (TYPE_INT_ARGB) and the file
 * it came from, its canvas mesh and alpha mask, the rest rig, the skinning settings, the pose (as
 * {@link LocalPose} local rotations) and the weight maps painted by hand, each kept by the
 * {@link WeightKey} it was painted for (kept for undo, never evicted), the clip being made on
 * the timeline ({@link Timeline}; a new document has one without keys), whether the body parts are
 * on, and the part maps edited by hand, each kept by the {@link PartKey} it was made for (kept like
 * the painted weights).
 *
 * <p>Every setter keeps the document consistent (the pose always has one rotation per bone, the
 * mesh always fits the picture). Setters called inside {@link #change(Runnable)} are reported to
 * the listeners once, with all the parts touched, when the whole change is done; outside one, each
 * setter is its own change. Confined to the editor's thread.
 */
public final class Document {
    private final List<DocumentListener> listeners = new CopyOnWriteArrayList<>();
    private final Map<WeightKey, Weights> painted = new HashMap<>();
    private final Map<PartKey, short[]> partLabels = new HashMap<>();
    private boolean parts;
    /** Alpha masks by picture (identity), so a picture met again keeps its weight key (undo of an import). */
    private final Map<BufferedImage, byte[]> masks = new WeakHashMap<>();
    private final EnumSet<DocumentPart> pending = EnumSet.noneOf(DocumentPart.class);
    private int depth;

    private BufferedImage picture;
    private Path picturePath;
    private byte[] alphaMask;
    private CanvasMesh mesh;
    private SkeletonData rig;
    private BindSettings settings;
    private LocalPose pose;
    private WeightKey key;
    private Timeline timeline = Timeline.empty(null);

    public Document(DocumentState state) {
        install(state);
        pending.clear();
    }

    // ------------------------------------------------------------------ reading

    /** The picture, TYPE_INT_ARGB; do not modify. */
    public BufferedImage picture() {
        return picture;
    }

    /** The file the picture came from, or null. */
    public Path picturePath() {
        return picturePath;
    }

    /** The picture's alpha, one byte per pixel ({@link AlphaMask}); do not modify. */
    public byte[] alphaMask() {
        return alphaMask;
    }

    /** The canvas mesh (immutable). */
    public CanvasMesh mesh() {
        return mesh;
    }

    /** The rest skeleton. */
    public SkeletonData rig() {
        return rig;
    }

    public BindSettings settings() {
        return settings;
    }

    /** The pose, one local rotation per bone of {@link #rig()}. */
    public LocalPose pose() {
        return pose;
    }

    /** What the weights of this document depend on now. */
    public WeightKey weightKey() {
        return key;
    }

    /** The clip being made: its keys, frame rate and loop. */
    public Timeline timeline() {
        return timeline;
    }

    /** The painted weight map for {@code k}, or null. The live object: change it through {@link #paint}. */
    public Weights painted(WeightKey k) {
        return painted.get(k);
    }

    /** The painted weight map for the document as it is now, or null. */
    public Weights paintedNow() {
        return painted.get(key);
    }

    /** Whether the picture is cut into body parts. */
    public boolean partsOn() {
        return parts;
    }

    /** What an edited part map of the document as it is now is kept by. */
    public PartKey partKey() {
        return new PartKey(picture, rig);
    }

    /** The part labels edited by hand for {@code k} (one per pixel), or null for the automatic map; the live array, do not modify. */
    public short[] partLabels(PartKey k) {
        return partLabels.get(k);
    }

    /** Everything but the painted weights and the parts, as one value. */
    public DocumentState state() {
        return new DocumentState(picture, picturePath, mesh, rig, settings, pose);
    }

    // ------------------------------------------------------------------ changing

    public void addListener(DocumentListener l) {
        listeners.add(l);
    }

    public void removeListener(DocumentListener l) {
        listeners.remove(l);
    }

    /**
     * Runs {@code body} as one change: its setters are reported to the listeners once, after it
     * returns (also when it throws). Changes may nest; the outermost reports.
     *
     * @return the parts the change touched
     */
    public Set<DocumentPart> change(Runnable body) {
        depth++;
        EnumSet<DocumentPart> touched;
        try {
            body.run();
        } finally {
            depth--;
            touched = EnumSet.copyOf(pending);
            if (depth == 0) {
                pending.clear();
                if (!touched.isEmpty()) {
                    for (DocumentListener l : listeners) {
                        l.documentChanged(touched);
                    }
                }
            }
        }
        return touched;
    }

    /** Replaces every part but the painted weights (which stay, by the key they were painted for). */
    public void install(DocumentState d) {
        change(() -> {
            alphaMask = masks.computeIfAbsent(d.picture(), AlphaMask::of);
            picture = d.picture();
            picturePath = d.picturePath();
            mesh = d.mesh();
            rig = d.rig();
            settings = d.settings();
            pose = d.pose();
            rekey();
            touch(DocumentPart.PICTURE, DocumentPart.RIG, DocumentPart.SETTINGS, DocumentPart.POSE);
        });
    }

    /** A new rig and the pose on it. */
    public void setRig(SkeletonData r, LocalPose p) {
        if (p.boneCount() != r.boneCount()) {
            throw new IllegalArgumentException("the pose has " + p.boneCount() + " bones, the rig " + r.boneCount());
        }
        change(() -> {
            rig = r;
            pose = p;
            rekey();
            touch(DocumentPart.RIG, DocumentPart.POSE);
        });
    }

    /** A new pose on the same rig. */
    public void setPose(LocalPose p) {
        if (p.boneCount() != rig.boneCount()) {
            throw new IllegalArgumentException("the pose has " + p.boneCount() + " bones, the rig " + rig.boneCount());
        }
        change(() -> {
            pose = p;
            touch(DocumentPart.POSE);
        });
    }

    /** A new timeline: a key added, moved or deleted, another ease, rate or loop, a new or opened clip. */
    public void setTimeline(Timeline t) {
        change(() -> {
            timeline = t;
            touch(DocumentPart.TIMELINE);
        });
    }

    /** New skinning settings; a new cell size or trimming meshes the picture again. */
    public void setSettings(BindSettings s) {
        change(() -> {
            boolean remesh = s.cell() != settings.cell() || s.trim() != settings.trim();
            settings = s;
            if (remesh) {
                mesh = s.canvasFor(picture);
                touch(DocumentPart.PICTURE);
            }
            rekey();
            touch(DocumentPart.SETTINGS);
        });
    }

    /** Keeps {@code w} as the painted weights for {@code k}, or forgets them ({@code w == null}). */
    public void setPainted(WeightKey k, Weights w) {
        change(() -> {
            if (w == null) {
                painted.remove(k);
            } else {
                painted.put(k, w);
            }
            touch(DocumentPart.WEIGHTS);
        });
    }

    /** Applies ({@code redo}) or takes back a brush stroke on the painted weights for {@code k}, if any. */
    public void paint(WeightKey k, WeightEdit stroke, boolean redo) {
        Weights w = painted.get(k);
        if (w == null) {
            return; // cannot happen: painted maps are never dropped while their edits live
        }
        change(() -> {
            if (redo) {
                stroke.redo(w);
            } else {
                stroke.undo(w);
            }
            touch(DocumentPart.WEIGHTS);
        });
    }

    /** Turns the body parts on or off. */
    public void setPartsOn(boolean on) {
        change(() -> {
            parts = on;
            touch(DocumentPart.PARTS);
        });
    }

    /** Keeps {@code labels} (one per pixel, owned from now on) as the edited part map for {@code k}, or forgets it (null). */
    public void setPartLabels(PartKey k, short[] labels) {
        change(() -> {
            if (labels == null) {
                partLabels.remove(k);
            } else {
                partLabels.put(k, labels);
            }
            touch(DocumentPart.PARTS);
        });
    }

    /** Applies ({@code redo}) or takes back a change of the edited part map for {@code k}, if any. */
    public void relabel(PartKey k, PartRelabel r, boolean redo) {
        short[] labels = partLabels.get(k);
        if (labels == null) {
            return; // cannot happen: edited maps are never dropped while their edits live
        }
        change(() -> {
            r.apply(labels, redo);
            touch(DocumentPart.PARTS);
        });
    }

    /** Parts off and every edited part map forgotten (a new document). */
    public void clearParts() {
        change(() -> {
            parts = false;
            partLabels.clear();
            touch(DocumentPart.PARTS);
        });
    }

    /** Forgets every painted weight map (a new document). */
    public void clearPainted() {
        change(() -> {
            painted.clear();
            touch(DocumentPart.WEIGHTS);
        });
    }

    private void rekey() {
        key = WeightKey.of(mesh, alphaMask, rig, settings);
    }

    private void touch(DocumentPart... parts) {
        pending.addAll(List.of(parts));
    }
}
