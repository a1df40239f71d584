package org.posegen.editor;

import org.posegen.animation.ResolvedClip;
import org.posegen.animation.Timeline;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Skeleton;
import org.posegen.skinning.Deformer;

/**
 * The onion skin: the character deformed into the poses of the keys next to the playhead, the
 * last key before it and the first after it, for the view to draw faint behind the character.
 * Positions are x y per vertex in picture pixels, in arrays of its own, rewritten only when the
 * neighbouring keys, the clip or the binding changed. Confined to the editor's thread.
 */
public final class OnionSkin {
    /** The key before the playhead and the key after it. */
    public static final int BEFORE = 0;
    public static final int AFTER = 1;

    private final Playback playback;
    private final float[][] positions = new float[2][];
    private final int[] keys = {-1, -1};
    private final ResolvedClip[] shownClip = new ResolvedClip[2];
    private RiggedCharacter character;
    private Object influences;
    private Deformer deformer;
    private Skeleton skeleton;
    private long version;

    public OnionSkin(Playback playback) {
        this.playback = playback;
    }

    /**
     * Brings the skins up to date for the character bound now (null: none) and the playhead.
     *
     * @return a number that changes whenever a skin's positions changed (to know when to upload them)
     */
    public long update(EditorSession session) {
        RiggedCharacter c = session.character();
        ResolvedClip clip = playback.clip();
        if (c != character) {
            character = c;
            positions[0] = positions[1] = null;
            keys[0] = keys[1] = -1;
            deformer = c == null ? null : new Deformer(c.rig().boneCount(), c.settings().blend());
            skeleton = c == null ? null : new Skeleton(c.rig());
            version++;
        }
        if (c != null && (c.influences() != influences || deformer.mode() != c.settings().blend())) {
            influences = c.influences(); // new weights, or another blend: every skin again
            deformer.setMode(c.settings().blend());
            keys[0] = keys[1] = -1;
            shownClip[0] = shownClip[1] = null;
        }
        Timeline t = session.document().timeline();
        for (int side = BEFORE; side <= AFTER; side++) {
            int k = c == null || clip == null || clip.rig() != c.rig() ? -1
                    : side == BEFORE ? t.keyBefore(playback.time()) : t.keyAfter(playback.time());
            if (k == keys[side] && clip == shownClip[side]) {
                continue;
            }
            keys[side] = k;
            shownClip[side] = clip;
            version++;
            if (k < 0) {
                continue;
            }
            if (positions[side] == null || positions[side].length != c.positions().length) {
                positions[side] = new float[c.positions().length];
            }
            skeleton.setToRest();
            skeleton.setAngles(playback.keyAngles(k));
            deformer.deform(c.mesh(), c.influences(), skeleton, positions[side]);
        }
        return version;
    }

    /** The key whose pose skin {@code side} shows ({@link #BEFORE} or {@link #AFTER}), or -1 when it shows none. */
    public int key(int side) {
        return keys[side];
    }

    /** The deformed positions of skin {@code side}, or null when it shows none; the live array, do not modify. */
    public float[] positions(int side) {
        return keys[side] < 0 ? null : positions[side];
    }
}
