package org.posegen.editor;

import java.nio.file.Path;

import org.posegen.animation.Clip;
import org.posegen.animation.ClipKey;
import org.posegen.animation.Ease;
import org.posegen.animation.Timeline;
import org.posegen.editor.document.Document;
import org.posegen.editor.edit.TimelineEdit;
import org.posegen.io.ClipIO;
import org.posegen.io.InputException;
import org.posegen.skeleton.LocalPose;

/**
 * The timeline operations of a session, each one undoable {@link TimelineEdit}: a key added at a
 * time from the pose shown, deleted, moved, its ease set; the clip's rate and loop; a new clip, a
 * clip opened from or saved to a clip file ({@code poses/clips} format). Times are seconds.
 * Confined to the editor's thread, like the session.
 */
public final class ClipOperations {
    private final EditorSession session;

    public ClipOperations(EditorSession session) {
        this.session = session;
    }

    /** The clip on the timeline. */
    public Timeline timeline() {
        return doc().timeline();
    }

    /**
     * A key at {@code time} holding the pose shown now (the playhead's, or the document's); a key
     * already there takes the pose and keeps its ease.
     */
    public void addKey(double time) {
        session.gestures().cancelGesture();
        LocalPose shown = session.posing().shownPose();
        int same = timeline().keyAt(time);
        Ease ease = same >= 0 ? timeline().key(same).ease() : Ease.LINEAR;
        ClipKey key = ClipKey.inline(time, shown.toPose("key", doc().rig()), ease);
        session.perform(TimelineEdit.addKey(doc(), key));
    }

    /** Deletes key {@code k}. */
    public void deleteKey(int k) {
        checkKey(k);
        session.perform(TimelineEdit.deleteKey(doc(), k));
    }

    /**
     * Moves key {@code k} to {@code time} (nothing when it is there already).
     *
     * @throws IllegalArgumentException when another key is at that time, or the time is out of range
     */
    public void moveKey(int k, double time) {
        checkKey(k);
        if (Math.abs(timeline().key(k).time() - time) > Timeline.SAME_TIME) {
            session.perform(TimelineEdit.moveKey(doc(), k, time));
        }
    }

    /** Sets the ease from key {@code k} to the next (nothing when it is that already). */
    public void setEase(int k, Ease e) {
        checkKey(k);
        if (!timeline().key(k).ease().equals(e)) {
            session.perform(TimelineEdit.setEase(doc(), k, e));
        }
    }

    /** Sets the clip's frame rate. @throws org.posegen.animation.ClipException for a rate out of range */
    public void setFps(double fps) {
        if (fps != timeline().fps()) {
            session.perform(TimelineEdit.setFps(doc(), fps));
        }
    }

    public void setLoop(boolean loop) {
        if (loop != timeline().loop()) {
            session.perform(TimelineEdit.setLoop(doc(), loop));
        }
    }

    /** Starts a new clip without keys. */
    public void newClip(String name) {
        session.perform(TimelineEdit.newClip(doc(), name));
    }

    /**
     * Opens a clip file onto the timeline (its keys' pose names looked up in the stored poses). A key
     * naming bones the rig lacks is kept; it applies to the bones the rig has (see {@link Playback}).
     *
     * @throws InputException naming the file and the problem; nothing changes
     */
    public void openClip(Path file) {
        Clip c = ClipIO.read(file);
        String name = file.getFileName() == null ? file.toString() : file.getFileName().toString();
        session.perform(TimelineEdit.openClip(doc(), name, Timeline.of(c)));
    }

    /**
     * Writes the clip as a clip file, atomically: as it plays ({@link Timeline#toClip()}).
     *
     * @throws IllegalStateException when the clip has no keys
     * @throws InputException when the file cannot be written
     */
    public void saveClip(Path file) {
        Clip c = timeline().toClip();
        if (c == null) {
            throw new IllegalStateException("the clip has no keys yet: add a key (K) before saving it");
        }
        ClipIO.write(file, c);
    }

    private void checkKey(int k) {
        if (k < 0 || k >= timeline().keyCount()) {
            throw new IllegalArgumentException("no key " + k + " (the clip has " + timeline().keyCount() + ")");
        }
    }

    private Document doc() {
        return session.document();
    }
}
