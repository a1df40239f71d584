package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.posegen.animation.ClipKey;
import org.posegen.animation.Ease;
import org.posegen.animation.ResolvedClip;
import org.posegen.animation.Timeline;
import org.posegen.frames.FrameSource;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;

/**
 * The timeline through a session: keys from the pose shown, each operation one undo step, the
 * playhead posing the character exactly as {@code animate} does, playing by a fake clock, the
 * onion skin at the neighbouring keys.
 */
class PlaybackTest extends PoseDocumentTestBase {
    private long now;
    private ClipOperations clips;
    private Playback playback;

    private int bone(String name) {
        return model.rig().indexOf(name);
    }

    private void setUp() {
        clips = new ClipOperations(model);
        playback = new Playback(model, () -> now);
    }

    /** Key 0 at rest, key 1 at 1 s with the right arm raised and the head turned. */
    private void twoKeys() {
        setUp();
        clips.addKey(0);
        model.posing().rotateBone(bone("upper_arm_r"), Math.toRadians(80), false);
        model.posing().rotateBone(bone("head"), Math.toRadians(-30), false);
        clips.addKey(1);
    }

    /** What {@code animate} draws at time t: the same clip resolved and posed on a fresh skeleton. */
    private double[] animateAngles(double t) {
        ResolvedClip r = ResolvedClip.of(model.document().timeline().toClip(), model.rig());
        Skeleton s = new Skeleton(model.rig());
        r.pose(t, s, new double[model.rig().boneCount()]);
        return s.angles();
    }

    private double[] drawnAngles() {
        double[] a = new double[model.rig().boneCount()];
        for (int b = 0; b < a.length; b++) {
            a[b] = model.display().angle(b);
        }
        return a;
    }

    private double[] shownAngles() {
        Skeleton s = new Skeleton(model.rig());
        model.posing().shownPose().applyTo(s);
        return s.angles();
    }

    @Test
    void keysComeFromThePoseShownAndEachIsOneUndoStep() {
        twoKeys();
        Timeline t = model.document().timeline();
        assertEquals(2, t.keyCount());
        assertEquals(0, t.key(0).time(), 0);
        assertEquals(60, t.key(1).pose().anglesDegrees().get("head"), 1e-3, "the head turned from 90 by -30 degrees");
        assertEquals("Undo Add key at 1 s", model.undoName());
        model.undo();
        assertEquals(1, model.document().timeline().keyCount(), "undo removes the key");
        model.redo();
        assertEquals(2, model.document().timeline().keyCount());

        clips.moveKey(1, 2);
        assertEquals(2, model.document().timeline().key(1).time(), 0);
        clips.setEase(0, Ease.SMOOTH);
        clips.setFps(12);
        clips.setLoop(true);
        clips.deleteKey(0);
        assertEquals("Undo Delete key at 0 s", model.undoName());
        for (int i = 0; i < 5; i++) {
            model.undo();
        }
        assertEquals(t, model.document().timeline(), "five steps back: the two keys as added");
    }

    @Test
    void thePlayheadPosesTheCharacterAsAnimateDoesWithoutChangingTheDocument() {
        twoKeys();
        clips.setEase(0, Ease.bezier(0.42, 0, 0.58, 1));
        double[] docPose = model.pose().toArray();
        for (double t : new double[]{0, 0.3, 0.5, 0.77, 1, 1.5}) {
            playback.seek(t);
            assertTrue(model.isPreviewing());
            assertArrayEquals(animateAngles(t), shownAngles(), 1e-9, "at " + t + " s");
            assertArrayEquals(animateAngles(t), drawnAngles(), 1e-4, "drawn at " + t + " s");
        }
        assertArrayEquals(docPose, model.pose().toArray(), 0, "scrubbing is no edit");
        int arm = bone("upper_arm_r");
        playback.seek(0);
        assertEquals(model.posing().shownPose().rotation(arm), model.gestures().shownRotation(arm), 0,
                "the bone panel's turn is the one shown");
        assertTrue(Math.abs(model.gestures().shownRotation(arm) - docPose[arm]) > 0.1, "at 0 s the arm is down, raised in the document's pose");
        assertEquals("Undo Set ease of key at 0 s to [0.42, 0, 0.58, 1]", model.undoName());

        // the deformed picture is the character posed that way
        playback.seek(0.5);
        RiggedCharacter reference = RiggedCharacter.bind(model.picture(), model.rig(), model.settings(),
                model.mesh(), model.character().weights());
        reference.setAngles(animateAngles(0.5));
        assertArrayEquals(reference.positions(), model.positions(), 1e-2f);
    }

    @Test
    void playingFollowsTheClockFrameByFrameAndLoops() {
        twoKeys();
        clips.setFps(10);
        clips.setLoop(true);
        playback.seek(0);
        playback.play();
        assertTrue(playback.isPlaying());
        now += 250_000_000L; // 0.25 s: frame 2 at 10 fps
        assertTrue(playback.tick());
        assertEquals(0.2, playback.time(), 1e-12);
        assertArrayEquals(animateAngles(0.2), shownAngles(), 1e-9);
        now += 1_000_000_000L; // 1.25 s: past the end, wrapped
        playback.tick();
        assertEquals(0.2, playback.time(), 1e-9, "a loop wraps at its duration");
        playback.pause();
        now += 300_000_000L;
        assertFalse(playback.tick(), "paused: the playhead stays");
        assertEquals(0.2, playback.time(), 1e-9);

        clips.setLoop(false);
        playback.play();
        now += 5_000_000_000L;
        assertFalse(playback.tick(), "a clip that does not loop stops at its end");
        assertEquals(1, playback.time(), 0);
        playback.play();
        assertEquals(0, playback.time(), 0, "playing again at the end starts over");
    }

    @Test
    void previousAndNextKeyAndAnEmptyClip() {
        setUp();
        playback.seek(0.4);
        playback.play();
        assertFalse(playback.isPlaying(), "nothing to play without keys");
        assertFalse(model.isPreviewing(), "nothing to show");
        twoKeys();
        playback.seek(0.4);
        playback.nextKey();
        assertEquals(1, playback.time(), 0);
        playback.nextKey();
        assertEquals(1, playback.time(), 0, "no key after the last");
        playback.previousKey();
        assertEquals(0, playback.time(), 0);
    }

    @Test
    void aKeyAddedAtThePlayheadHoldsThePoseShownThereAndEditsStartFromIt() {
        twoKeys();
        playback.seek(0.5);
        double[] mid = shownAngles();
        clips.addKey(0.5);
        ResolvedClip r = ResolvedClip.of(model.document().timeline().toClip(), model.rig());
        assertArrayEquals(mid, r.keyAngles(1), 1e-4, "the key holds the in-between shown (to the 0.001 degree of a pose)");

        playback.seek(0.5);
        int arm = bone("lower_arm_l");
        model.gestures().beginRotation(arm);
        model.gestures().rotateLive(0.4);
        model.gestures().endGesture();
        Skeleton s = new Skeleton(model.rig());
        model.pose().applyTo(s);
        assertEquals(mid[bone("upper_arm_r")], s.angle(bone("upper_arm_r")), 1e-4, "the drag started from the pose shown");
    }

    @Test
    void aTweenIntoTheDocumentsPoseIsShownButEditsStartFromTheDocumentsPose() {
        twoKeys();
        double[] mid = model.pose().toArray();
        mid[bone("head")] += 0.7;
        model.previewRotations(mid); // a stored pose's tween, on its way to the document's pose
        assertTrue(model.isPreviewing());
        assertEquals(model.pose(), model.posing().shownPose(), "a tween is not adopted");
        assertEquals(mid[bone("head")], model.gestures().shownRotation(bone("head")), 0, "but it is what is shown");
        playback.seek(0);
        assertFalse(model.pose().equals(model.posing().shownPose()), "the playhead's pose is adopted");
    }

    @Test
    void theOnionSkinShowsTheKeysBeforeAndAfterThePlayhead() {
        twoKeys();
        clips.addKey(2);
        OnionSkin onion = new OnionSkin(playback);
        playback.seek(1);
        long v = onion.update(model);
        assertEquals(0, onion.key(OnionSkin.BEFORE));
        assertEquals(2, onion.key(OnionSkin.AFTER));
        RiggedCharacter reference = RiggedCharacter.bind(model.picture(), model.rig(), model.settings(),
                model.mesh(), model.character().weights());
        reference.setAngles(ResolvedClip.of(model.document().timeline().toClip(), model.rig()).keyAngles(0));
        assertArrayEquals(reference.positions(), onion.positions(OnionSkin.BEFORE), 1e-3f);
        assertEquals(v, onion.update(model), "nothing changed: nothing deformed again");
        playback.seek(2);
        assertTrue(onion.update(model) != v);
        assertEquals(1, onion.key(OnionSkin.BEFORE));
        assertNull(onion.positions(OnionSkin.AFTER), "no key after the last");
    }

    @Test
    void keysNamingBonesTheRigLacksApplyToTheOthersWithANotice() {
        setUp();
        Pose p = new Pose("k", Map.of("head", 60.0, "tail", 10.0));
        Timeline t = Timeline.empty("t").withKey(ClipKey.inline(0, p, Ease.LINEAR))
                .withKey(ClipKey.inline(1, new Pose("k", Map.of("head", 120.0)), Ease.LINEAR));
        model.perform(org.posegen.editor.edit.TimelineEdit.openClip(model.document(), "t.json", t));
        playback.seek(0);
        assertEquals(60, Math.toDegrees(model.display().angle(bone("head"))), 1e-6);
        String n = playback.takeNotice();
        assertNotNull(n);
        assertTrue(n.contains("tail"), n);
        assertNull(playback.takeNotice(), "said once");
    }

    @Test
    void aStoredPoseNamingBonesTheRigLacksAppliesToTheOthersWithANotice() {
        List<String> missing = model.posing().loadPose(new Pose("odd", Map.of("head", 60.0, "tail", 10.0, "wing_l", 3.0)));
        assertEquals(java.util.Set.of("tail", "wing_l"), java.util.Set.copyOf(missing));
        assertEquals(60, Math.toDegrees(model.display().angle(bone("head"))), 1e-6);
        String n = model.takeNotice();
        assertTrue(n.contains("tail") && n.contains("wing_l") && !n.contains("head"), n);
        assertEquals("Undo Load pose odd", model.undoName());
    }

    @Test
    void mirroringThePoseIsOneEditAndTwiceTheIdentity() {
        model.posing().rotateBone(bone("upper_arm_r"), Math.toRadians(70), false);
        double[] before = model.pose().toArray();
        double armR = model.display().angle(bone("upper_arm_r"));
        model.posing().mirrorPose();
        assertEquals("Undo Mirror pose", model.undoName());
        assertEquals(org.posegen.math.Angles.normalize(Math.PI - armR), model.display().angle(bone("upper_arm_l")), 1e-9,
                "the left arm takes the right's mirrored angle");
        model.posing().mirrorPose();
        assertArrayEquals(before, model.pose().toArray(), 1e-9);
        model.undo();
        model.undo();
        assertArrayEquals(before, model.pose().toArray(), 0);
    }

    @Test
    void frameSourceOfTheEditorsClipIsWhatExportWrites() {
        twoKeys();
        clips.setFps(4);
        FrameSource f = FrameSource.of(playback.clip());
        assertEquals(5, f.frameCount(), "1 s at 4 fps, once: 0, 0.25, .., 1");
    }
}
