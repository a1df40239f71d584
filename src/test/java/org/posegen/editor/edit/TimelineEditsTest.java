package org.posegen.editor.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.posegen.animation.ClipKey;
import org.posegen.animation.Ease;
import org.posegen.animation.Timeline;
import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentPart;
import org.posegen.editor.document.DocumentState;
import org.posegen.io.PictureIO;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.TestRigs;

/** Every timeline edit against a {@link Document} alone: one step there and back, named from its data. */
class TimelineEditsTest {
    private final Document doc = new Document(state());
    private final List<Set<DocumentPart>> heard = new ArrayList<>();

    TimelineEditsTest() {
        doc.addListener(p -> heard.add(EnumSet.copyOf(p)));
    }

    private static DocumentState state() {
        SkeletonData rig = TestRigs.biped();
        BufferedImage pic = PictureIO.toArgb(TestRigs.pictureOf(rig, 400, 500));
        BindSettings s = new BindSettings(SkinningMethod.GAUSSIAN, Double.NaN, 10, true);
        return new DocumentState(pic, null, s.canvasFor(pic), rig, s, LocalPose.rest(rig));
    }

    private static ClipKey key(double t, double head) {
        return ClipKey.inline(t, new Pose("k", Map.of("head", head)), Ease.LINEAR);
    }

    /** Performs, undoes and redoes {@code e}, checking the timeline each way; returns the timeline after. */
    private Timeline step(DocumentEdit e) {
        Timeline before = doc.timeline();
        heard.clear();
        doc.change(e::perform);
        Timeline after = doc.timeline();
        assertEquals(List.of(EnumSet.of(DocumentPart.TIMELINE)), heard, "one change of the timeline only");
        doc.change(e::undo);
        assertSame(before, doc.timeline());
        doc.change(e::redo);
        assertSame(after, doc.timeline());
        assertNull(e.mode(true), "the mode stays");
        assertTrue(e.selection(true).isEmpty(), "the selection stays");
        return after;
    }

    @Test
    void aNewDocumentHasAnEmptyClip() {
        assertEquals(0, doc.timeline().keyCount());
        assertEquals(Timeline.DEFAULT_FPS, doc.timeline().fps(), 0);
        assertFalse(doc.timeline().loop());
    }

    @Test
    void addingDeletingAndMovingKeys() {
        TimelineEdit add = TimelineEdit.addKey(doc, key(0, 90));
        assertEquals("Add key at 0 s", add.name());
        step(add);
        step(TimelineEdit.addKey(doc, key(0.5, 120)));
        TimelineEdit set = TimelineEdit.addKey(doc, key(0.5, 60));
        assertEquals("Set key at 0.5 s", set.name());
        Timeline t = step(set);
        assertEquals(2, t.keyCount());
        assertEquals(60, t.key(1).pose().anglesDegrees().get("head"), 0);

        TimelineEdit move = TimelineEdit.moveKey(doc, 1, 1.25);
        assertEquals("Move key from 0.5 s to 1.25 s", move.name());
        assertEquals(1.25, step(move).key(1).time(), 0);

        TimelineEdit delete = TimelineEdit.deleteKey(doc, 0);
        assertEquals("Delete key at 0 s", delete.name());
        t = step(delete);
        assertEquals(1, t.keyCount());
        assertEquals(1.25, t.key(0).time(), 0);
    }

    @Test
    void easeRateLoopAndWholeClips() {
        doc.setTimeline(Timeline.empty("w").withKey(key(0, 90)).withKey(key(1, 100)));
        TimelineEdit ease = TimelineEdit.setEase(doc, 0, Ease.bezier(0.42, 0, 0.58, 1));
        assertEquals("Set ease of key at 0 s to [0.42, 0, 0.58, 1]", ease.name());
        assertEquals(Ease.bezier(0.42, 0, 0.58, 1), step(ease).key(0).ease());

        TimelineEdit fps = TimelineEdit.setFps(doc, 12);
        assertEquals("Set clip rate to 12 fps", fps.name());
        assertEquals(12, step(fps).fps(), 0);
        TimelineEdit loop = TimelineEdit.setLoop(doc, true);
        assertEquals("Loop the clip", loop.name());
        assertTrue(step(loop).loop());

        TimelineEdit fresh = TimelineEdit.newClip(doc, "jump");
        assertEquals("New clip", fresh.name());
        Timeline t = step(fresh);
        assertEquals("jump", t.name());
        assertEquals(0, t.keyCount());

        Timeline opened = Timeline.empty("walk").withKey(key(0, 80)).withFps(30);
        TimelineEdit open = TimelineEdit.openClip(doc, "walk.json", opened);
        assertEquals("Open clip walk.json", open.name());
        assertSame(opened, step(open));
    }
}
