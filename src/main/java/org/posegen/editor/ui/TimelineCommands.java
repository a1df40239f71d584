package org.posegen.editor.ui;

import java.nio.file.Path;

import org.posegen.animation.Timeline;
import org.posegen.editor.ClipOperations;
import org.posegen.editor.OnionSkin;
import org.posegen.editor.Playback;
import org.posegen.editor.RecentFolders;
import org.posegen.io.Home;

/**
 * The timeline's commands (the Timeline menu, File ▸ New/Open/Save Clip, View ▸ Onion Skin): play
 * and pause, the previous and next key, a key added or deleted at the playhead, clip files. Holds
 * the session's {@link ClipOperations}, {@link Playback} (on the system clock) and {@link OnionSkin}.
 * Runs on the event thread.
 */
final class TimelineCommands {
    private final Commands c;
    private final ClipOperations clips;
    private final Playback playback;
    private final OnionSkin onion;

    TimelineCommands(Commands c) {
        this.c = c;
        this.clips = new ClipOperations(c.model());
        this.playback = new Playback(c.model(), System::nanoTime);
        this.onion = new OnionSkin(playback);
    }

    ClipOperations clips() {
        return clips;
    }

    Playback playback() {
        return playback;
    }

    OnionSkin onion() {
        return onion;
    }

    /** Tells the user a problem of a control's change. */
    void failed(String what, RuntimeException e) {
        c.prompts().failed(what, e);
    }

    /** Shows the playback's notice (keys naming bones the rig lacks) in the status bar, if there is one. */
    void showNotice() {
        String n = playback.takeNotice();
        if (n != null) {
            c.status(n);
        }
    }

    private Timeline timeline() {
        return c.model().document().timeline();
    }

    void playPause() {
        if (timeline().keyCount() == 0) {
            c.status("The clip has no keys yet: pose the character and press K to add a key at the playhead");
            return;
        }
        playback.toggle();
    }

    void previousKey() {
        playback.previousKey();
    }

    void nextKey() {
        playback.nextKey();
    }

    void toStart() {
        playback.seek(0);
    }

    /** A key at the playhead (on the frame grid) from the pose shown. */
    void addKey() {
        playback.pause();
        double t = timeline().snap(playback.time());
        clips.addKey(t);
        c.status("Key at " + Timeline.seconds(t) + " (" + timeline().keyCount() + " keys)");
    }

    /** Deletes the key at the playhead. */
    void deleteKey() {
        int k = timeline().keyAt(playback.time());
        if (k < 0) {
            c.status("No key at the playhead: move it onto a key first (, and . go to the previous and next key)");
            return;
        }
        playback.pause();
        clips.deleteKey(k);
        playback.show();
    }

    void newClip() {
        playback.pause();
        clips.newClip(null);
        playback.seek(0);
    }

    void openClip() {
        Path last = c.folders().last(RecentFolders.Kind.CLIP);
        Path f = c.prompts().openFile("Open clip", Prompts.FileKind.CLIP, last != null ? last : Home.clipFolders().get(0));
        if (f == null) {
            return;
        }
        playback.pause();
        clips.openClip(f);
        c.folders().used(RecentFolders.Kind.CLIP, f);
        playback.seek(0);
        c.status("Clip " + timeline().name() + ": " + timeline().keyCount() + " keys, " + Timeline.seconds(timeline().duration()));
    }

    void saveClip() {
        if (timeline().keyCount() == 0) {
            c.status("The clip has no keys yet: add a key (K) before saving it");
            return;
        }
        Path last = c.folders().last(RecentFolders.Kind.CLIP);
        Path folder = last != null ? last : Home.userClips();
        try {
            java.nio.file.Files.createDirectories(folder);
        } catch (java.io.IOException e) {
            throw new org.posegen.io.InputException(folder, "cannot create the clip folder (" + e.getMessage() + ")", e);
        }
        Path f = c.prompts().saveFile("Save clip", Prompts.FileKind.CLIP, folder.resolve(timeline().name() + ".json"));
        if (f == null) {
            return;
        }
        clips.saveClip(f);
        c.folders().used(RecentFolders.Kind.CLIP, f);
        c.status("Saved clip " + timeline().name() + " to " + f);
    }
}
