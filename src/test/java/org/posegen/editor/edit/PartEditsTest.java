package org.posegen.editor.edit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.EnumSet;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.posegen.editor.document.Document;
import org.posegen.editor.document.DocumentPart;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.document.PartKey;
import org.posegen.io.PictureIO;
import org.posegen.parts.PartBrush;
import org.posegen.parts.PartGroups;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartMapper;
import org.posegen.parts.PartRelabel;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.TestRigs;

/** The body-part edits against a {@link Document} alone: the parts setting, a brush stroke, a second stroke, undo and redo. */
class PartEditsTest {
    private final Document doc = new Document(state());
    private final Set<DocumentPart> heard = EnumSet.noneOf(DocumentPart.class);

    private static DocumentState state() {
        SkeletonData rig = TestRigs.biped();
        BufferedImage pic = PictureIO.toArgb(TestRigs.pictureOf(rig, 400, 500));
        BindSettings s = new BindSettings(SkinningMethod.GAUSSIAN, Double.NaN, 10, true);
        return new DocumentState(pic, null, s.canvasFor(pic), rig, s, LocalPose.rest(rig));
    }

    private PartMap autoMap() {
        BufferedImage p = doc.picture();
        int w = p.getWidth(), h = p.getHeight();
        return PartMapper.compute(p.getRGB(0, 0, w, h, null, 0, w), w, h, PartGroups.of(doc.rig()), doc.settings().effectiveSigma(doc.mesh()));
    }

    @Test
    void partsOnIsOneEditAndUndoesToOff() {
        doc.addListener(heard::addAll);
        assertFalse(doc.partsOn());
        PartsOnEdit on = new PartsOnEdit(doc, true);
        doc.change(on::perform);
        assertTrue(doc.partsOn());
        assertEquals(Set.of(DocumentPart.PARTS), heard);
        assertEquals("Body parts on", on.getPresentationName());
        on.undo();
        assertFalse(doc.partsOn());
        on.redo();
        assertTrue(doc.partsOn());
        assertEquals("Body parts off", new PartsOnEdit(doc, false).name());
    }

    @Test
    void brushStrokesChangeTheEditedMapAndUndoBackToTheAutomaticOne() {
        PartMap auto = autoMap();
        PartKey key = doc.partKey();
        int w = auto.width(), h = auto.height();
        int torso = 0, head = auto.partAt(200, 60);
        assertTrue(head > 0, "the test biped's head is its own part");
        // first stroke: the edited map starts from the automatic one
        short[] first = auto.labels().clone();
        int moved = PartBrush.dab(first, w, h, 200, 150, 12, head);
        assertTrue(moved > 0);
        PartLabelsEdit a = new PartLabelsEdit(doc, key, auto.labels(), PartRelabel.between(auto.labels(), first), "Move pixels to head");
        a.perform();
        assertArrayEquals(first, doc.partLabels(key));
        assertEquals(head, doc.partLabels(key)[150 * w + 200]);
        assertEquals(torso, auto.partAt(200, 150), "the automatic map itself is not changed");
        // second stroke on the edited map
        short[] second = first.clone();
        PartBrush.dab(second, w, h, 200, 60, 8, torso);
        assertThrows(IllegalArgumentException.class, () -> new PartLabelsEdit(doc, key, first, PartRelabel.between(first, second), "x"),
                "a document with an edited map is changed, not started again");
        PartLabelsEdit b = new PartLabelsEdit(doc, key, null, PartRelabel.between(first, second), "Move pixels to torso");
        b.perform();
        assertArrayEquals(second, doc.partLabels(key));
        b.undo();
        assertArrayEquals(first, doc.partLabels(key));
        a.undo();
        assertNull(doc.partLabels(key), "back to the automatic map");
        a.redo();
        b.redo();
        assertArrayEquals(second, doc.partLabels(key));
        assertEquals(PartMap.NONE, doc.partLabels(key)[0], "a transparent corner stays in no part");
        // another rig is another key: its map is the automatic one
        assertNull(doc.partLabels(new PartKey(doc.picture(), TestRigs.biped())));
        doc.clearParts();
        assertNull(doc.partLabels(key));
        assertFalse(doc.partsOn());
        assertEquals(h * w, auto.labels().length);
    }
}
