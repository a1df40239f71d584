package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Test;
import org.posegen.editor.document.Mode;
import org.posegen.io.InputException;
import org.posegen.io.Json;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartedCharacter;

/** The session's body parts: the setting, the part brush and the cut tool as undo steps, the tinted display, and the project file. */
class BodyPartsSessionTest extends PoseDocumentTestBase {
    private int head() {
        return model.parts().map().groups().partOf(model.rig().indexOf("head"));
    }

    /** Turns the parts on and waits for the background to cut them. */
    private void partsOn() {
        model.parts().setOn(true);
        thread.awaitParts(model);
    }

    @Test
    void partsOnIsOneUndoStepAndCutsTheBoundCharacter() {
        model.bindNow();
        assertNull(model.parts().shown(), "off by default: the one canvas");
        model.parts().setOn(true);
        assertTrue(model.parts().on());
        assertEquals("Undo Body parts on", model.undoName());
        assertTrue(model.parts().cutting(), "cut in the background");
        assertNull(model.parts().shown(), "the one canvas until the first cut arrives");
        assertNull(model.parts().map(), "no map before it is made");
        thread.awaitParts(model);
        assertTrue(model.parts().lastMillis() >= 0);
        PartedCharacter pc = model.parts().shown();
        assertNotNull(pc);
        assertEquals(model.parts().map().partCount(), pc.partCount());
        assertTrue(pc.partCount() >= 10, "head, torso and two parts per limb");
        model.setMode(Mode.FIT);
        assertNull(model.parts().shown(), "fit mode shows the rest picture whole");
        model.setMode(Mode.POSE);
        model.undo();
        assertFalse(model.parts().on());
        assertNull(model.parts().shown());
        model.redo();
        assertTrue(model.parts().on());
    }

    @Test
    void aBrushStrokeIsOneEditShownTintedWhileDrawn() {
        partsOn();
        model.parts().setTinted(true);
        model.setMode(Mode.FIT);
        int head = head();
        int before = model.parts().partAt(200, 150);
        assertNotEquals(head, before);
        int plain = model.picture().getRGB(200, 150);
        assertNotEquals(plain, model.parts().tintedPicture().getRGB(200, 150), "tinted");
        int tintedBefore = model.parts().tintedPicture().getRGB(200, 150);
        model.parts().beginBrush(head);
        model.parts().brushDab(200, 145, 6);
        model.parts().brushDab(200, 150, 6);
        assertEquals(head, model.parts().partAt(200, 150), "the stroke shows while it is drawn");
        assertNotEquals(tintedBefore, model.parts().tintedPicture().getRGB(200, 150), "in the head's colour now");
        assertNull(model.document().partLabels(model.document().partKey()), "nothing in the document until the stroke ends");
        model.parts().endBrush();
        assertEquals(head, model.parts().partAt(200, 150));
        assertEquals("Undo Move pixels to " + model.parts().map().groups().name(head), model.undoName());
        model.undo();
        assertEquals(before, model.parts().partAt(200, 150), "one undo takes the whole stroke back");
        assertNull(model.document().partLabels(model.document().partKey()));
        model.redo();
        assertEquals(head, model.parts().partAt(200, 150));
        model.undo();
        model.undo();
        assertFalse(model.parts().on(), "then the parts setting");
    }

    /** The first row below the head's joint (going down from above it) whose pixel on the joint's column is not the head's. */
    static int belowHead(BodyParts parts, int head) {
        double[] j = parts.map().groups().joint(head);
        int y = (int) j[1] - 40;
        while (parts.partAt(j[0], y) != head) {
            y++;
        }
        while (parts.partAt(j[0], y) == head) {
            y++;
        }
        return y;
    }

    @Test
    void aCutThatCrossesNoTwoPartsChangesNothingAndSaysWhy() {
        partsOn();
        PartMap before = model.parts().map();
        String undo = model.undoName();
        model.takeNotice();
        float[] farAway = {2, 2, 20, 2}; // the picture's transparent corner
        assertFalse(model.parts().cut(farAway, 12));
        assertSame(before, model.parts().map(), "the map is unchanged");
        assertEquals(undo, model.undoName(), "no edit");
        String notice = model.takeNotice();
        assertTrue(notice != null && notice.contains("two parts meet"), notice);
    }

    @Test
    void aCutIsOneEdit() {
        partsOn();
        int head = head();
        double x = model.parts().map().groups().joint(head)[0];
        int below = belowHead(model.parts(), head);
        // a cut across the neck 6 px below the automatic one: the head's part ends there
        float y = below + 6;
        assertTrue(model.parts().cut(new float[]{(float) x - 15, y, (float) x + 15, y}, 12));
        assertEquals(head, model.parts().partAt(x, below + 3), "the head now reaches the stroke");
        assertNotEquals(head, model.parts().partAt(x, below + 9), "and not beyond it");
        assertTrue(model.undoName().startsWith("Undo Cut "), model.undoName());
        short[] after = model.document().partLabels(model.document().partKey()).clone();
        model.undo();
        assertNull(model.document().partLabels(model.document().partKey()));
        assertNotEquals(head, model.parts().partAt(x, below + 3));
        model.redo();
        assertArrayEquals(after, model.document().partLabels(model.document().partKey()));
    }

    /** A cut across the neck {@code dy} px below the automatic one (picture pixels, x y per point). */
    private float[] neckCut(int dy) {
        int head = head();
        double x = model.parts().map().groups().joint(head)[0];
        float y = belowHead(model.parts(), head) + dy;
        return new float[]{(float) x - 15, y, (float) x + 15, y};
    }

    @Test
    void aCutMadeForAnOlderMapIsDroppedWhenANewerEditCameMeanwhile() {
        partsOn();
        PartedCharacter first = model.parts().shown();
        assertTrue(model.parts().cut(neckCut(6), 12));
        assertTrue(model.parts().cutting(), "the new map is cut in the background");
        assertSame(first, model.parts().shown(), "meanwhile the view keeps the last parts");
        thread.awaitTask(); // the first cut's result is waiting for the editor's thread
        assertTrue(model.parts().cut(neckCut(8), 12), "a second edit before it is installed"); // 8 px: within the stroke radius of the head the first cut left
        short[] latest = model.document().partLabels(model.document().partKey()).clone();
        thread.drain();
        assertSame(first, model.parts().shown(), "the result for the first edit is not installed");
        assertTrue(model.parts().cutting(), "the second edit is cut instead");
        thread.awaitParts(model);
        assertNotSame(first, model.parts().shown());
        assertArrayEquals(latest, model.parts().shown().map().labels(), "the parts shown are those of the latest edit");
    }

    @Test
    void undoWhileCuttingEndsWithTheMapBeforeTheEdit() {
        partsOn();
        PartedCharacter first = model.parts().shown();
        short[] auto = model.parts().map().labels().clone();
        assertTrue(model.parts().cut(neckCut(6), 12));
        assertTrue(model.parts().cutting());
        thread.awaitTask();
        model.undo();
        thread.drain();
        assertSame(first, model.parts().shown(), "the cut's result arrived after the undo: not installed");
        assertArrayEquals(auto, model.parts().map().labels(), "the map in use is the one before the cut");
        thread.awaitParts(model);
        assertArrayEquals(auto, model.parts().shown().map().labels(), "and so are the parts shown");
        model.redo();
        thread.awaitParts(model);
        assertArrayEquals(model.document().partLabels(model.document().partKey()), model.parts().shown().map().labels());
    }

    @Test
    void partsThatCannotBeCutAreANoticeNotAnException() {
        short[] bad = new short[TestDocuments.W * TestDocuments.H];
        java.util.Arrays.fill(bad, (short) 99); // a part the map does not have, on every pixel
        model.document().change(() -> model.document().setPartLabels(model.document().partKey(), bad));
        model.parts().setOn(true);
        thread.awaitParts(model); // the background fails
        assertNull(model.parts().shown(), "the one canvas is shown");
        assertNull(model.parts().map());
        String why = model.parts().failure();
        assertNotNull(why);
        String notice = model.takeNotice();
        assertNotNull(notice);
        assertTrue(notice.startsWith("Body parts could not be cut: ") && notice.contains(why), notice);
        assertFalse(model.parts().cutting(), "not tried again for the same document");
        model.undo(); // the parts off again
        assertNull(model.parts().failure());
    }

    @Test
    void partsAndAnEditedMapSaveAndReopenTheSame() throws Exception {
        partsOn();
        model.setMode(Mode.FIT);
        model.parts().beginBrush(head());
        model.parts().brushDab(200, 150, 8);
        model.parts().endBrush();
        short[] labels = model.parts().map().labels().clone();
        Path file = dir.resolve("parts.posegen");
        model.loader().saveProject(file);
        assertEquals("auto", Json.read(file).get("parts").get("mode").asText());

        EditorSession other = new EditorSession(thread, TestDocuments.biped(Files.createDirectories(dir.resolve("x"))), Mode.FIT);
        try {
            other.loader().openProject(file);
            assertTrue(other.parts().on());
            assertArrayEquals(labels, other.parts().mapNow().labels(), "the part map reopens pixel for pixel");
            assertNull(other.takeNotice(), "an automatic map with a brush stroke opens without a word");
            assertFalse(other.canUndo(), "opening is not an edit");
            // parts off saves no parts, and a project without them opens with them off
            other.parts().setOn(false);
            Path off = dir.resolve("off.posegen");
            other.loader().saveProject(off);
            assertFalse(Json.read(off).has("parts"));
            model.loader().openProject(off);
            assertFalse(model.parts().on());
            assertNull(model.document().partLabels(model.document().partKey()));
        } finally {
            other.close();
        }
    }

    @Test
    void aDamagedPartMapOpensTheProjectWithTheAutomaticMapAndANoticeNamingTheProblem() throws Exception {
        model.parts().setOn(true);
        Path file = dir.resolve("damaged.posegen");
        model.loader().saveProject(file);
        byte[] saved = Files.readAllBytes(file);
        ObjectNode root = (ObjectNode) Json.read(file);
        ((ObjectNode) root.get("parts").get("map")).put("width", 399);
        ((ObjectNode) root.get("skinning")).put("method", "contour");
        Files.write(file, Json.bytes(root));
        byte[] damaged = Files.readAllBytes(file);
        model.takeNotice();
        model.loader().openProject(file);
        String notice = model.takeNotice();
        assertNotNull(notice, "the dropped map is told");
        assertTrue(notice.contains("damaged.posegen") && notice.contains("399x500") && notice.contains("found afresh"), notice);
        assertTrue(model.parts().on(), "the project's parts setting is kept");
        assertNull(model.document().partLabels(model.document().partKey()), "the automatic map is used");
        assertEquals(org.posegen.skinning.SkinningMethod.CONTOUR, model.settings().method(), "the rest of the project is the user's");
        assertArrayEquals(damaged, Files.readAllBytes(file), "opening does not touch the file");
        assertFalse(java.util.Arrays.equals(saved, damaged));
        ((ObjectNode) root.get("parts").get("map")).put("width", 400.0);
        Files.write(file, Json.bytes(root));
        model.loader().openProject(file);
        notice = model.takeNotice();
        assertTrue(notice != null && notice.contains("must be whole numbers"), notice);
        ((ObjectNode) root.get("parts").get("map")).put("width", 400);
        ((ObjectNode) root.get("parts")).put("mode", "sometimes");
        Files.write(file, Json.bytes(root));
        InputException e = assertThrows(InputException.class, () -> model.loader().openProject(file));
        assertTrue(e.getMessage().contains("\"mode\" must be auto or none"), e.getMessage());
        assertTrue(model.parts().on(), "a failed open leaves the session as it was");
    }

    @Test
    void aPartMapInManyPiecesOpensWithANoticeNamingTheScatteredParts() throws Exception {
        partsOn();
        PartMap auto = model.parts().mapNow();
        short[] scattered = auto.labels().clone();
        int w = auto.width(), head = head();
        for (int i = 0; i < scattered.length; i++) {
            int x = i % w, y = i / w;
            if (scattered[i] >= 0 && x % 20 == 0 && y % 20 == 0) {
                scattered[i] = (short) head; // single head pixels sprinkled over the whole character
            }
        }
        Path file = dir.resolve("scattered.posegen");
        model.loader().saveProject(file);
        ObjectNode root = (ObjectNode) Json.read(file);
        ((ObjectNode) root.get("parts")).set("map", org.posegen.io.PartMapIO.toJson(w, auto.height(), auto.groups().names(), scattered));
        Files.write(file, Json.bytes(root));
        model.takeNotice();
        model.loader().openProject(file);
        assertArrayEquals(scattered, model.parts().mapNow().labels(), "the map is kept as the user made it");
        String notice = model.takeNotice();
        assertNotNull(notice);
        int pieces = org.posegen.parts.PartPieces.counts(scattered, w, auto.height(), auto.partCount())[head];
        assertTrue(pieces > org.posegen.parts.PartPieces.MANY, "pieces " + pieces);
        assertTrue(notice.contains("scattered.posegen") && notice.contains(auto.groups().name(head) + " (" + pieces + " pieces)"), notice);
    }

    @Test
    void aPartMapWithLeftAndRightSwappedOpensWithANoticeNamingTheParts() throws Exception {
        partsOn();
        PartMap auto = model.parts().mapNow();
        assertTrue(org.posegen.parts.PartSides.swapped(auto.labels(), auto.width(), auto.groups()).isEmpty(), "the automatic map");
        int l = auto.groups().partOf(model.rig().indexOf("upper_arm_l")), r = auto.groups().partOf(model.rig().indexOf("upper_arm_r"));
        short[] swapped = auto.labels().clone();
        for (int i = 0; i < swapped.length; i++) {
            swapped[i] = swapped[i] == l ? (short) r : swapped[i] == r ? (short) l : swapped[i];
        }
        Path file = dir.resolve("swapped.posegen");
        model.loader().saveProject(file);
        ObjectNode root = (ObjectNode) Json.read(file);
        ((ObjectNode) root.get("parts")).set("map", org.posegen.io.PartMapIO.toJson(auto.width(), auto.height(), auto.groups().names(), swapped));
        Files.write(file, Json.bytes(root));
        model.takeNotice();
        model.loader().openProject(file);
        assertArrayEquals(swapped, model.parts().mapNow().labels(), "the map is kept as the user made it");
        String notice = model.takeNotice();
        assertTrue(notice != null && notice.contains("swapped") && notice.contains("swapped.posegen")
                && notice.contains(auto.groups().name(l)) && notice.contains(auto.groups().name(r)), notice);
    }
}
