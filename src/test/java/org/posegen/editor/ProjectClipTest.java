package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Test;
import org.posegen.animation.Clip;
import org.posegen.animation.Ease;
import org.posegen.animation.Timeline;
import org.posegen.editor.document.Mode;
import org.posegen.io.ClipIO;
import org.posegen.io.InputException;
import org.posegen.io.Json;

/** The clip on the timeline in the project file, and clip files opened and saved from the editor. */
class ProjectClipTest extends PoseDocumentTestBase {
    private Timeline makeClip() {
        ClipOperations clips = new ClipOperations(model);
        model.posing().rotateBone(model.rig().indexOf("upper_arm_l"), Math.toRadians(-50), false);
        clips.addKey(0.25);
        model.posing().rotateBone(model.rig().indexOf("head"), Math.toRadians(20), false);
        clips.addKey(1.5);
        clips.setEase(0, Ease.bezier(0.25, 0.1, 0.25, 1));
        clips.setFps(30);
        clips.setLoop(true);
        return model.document().timeline();
    }

    private EditorSession other() throws Exception {
        return new EditorSession(thread, TestDocuments.biped(Files.createDirectories(dir.resolve("other"))), Mode.FIT);
    }

    private static void assertSameClip(Timeline a, Timeline b) {
        assertEquals(a.name(), b.name());
        assertEquals(a.fps(), b.fps(), 0);
        assertEquals(a.loop(), b.loop());
        assertEquals(a.keyCount(), b.keyCount());
        for (int k = 0; k < a.keyCount(); k++) {
            assertEquals(a.key(k).time(), b.key(k).time(), 0, "time of key " + k);
            assertEquals(a.key(k).ease(), b.key(k).ease(), "ease of key " + k);
            assertEquals(a.key(k).pose().anglesDegrees(), b.key(k).pose().anglesDegrees(), "angles of key " + k);
        }
    }

    @Test
    void theClipIsSavedInTheProjectAndReopenedAsItWas() throws Exception {
        Timeline t = makeClip();
        Path file = dir.resolve("walk.posegen");
        model.loader().saveProject(file);
        assertTrue(Json.read(file).has("clip"));
        EditorSession o = other();
        try {
            o.loader().openProject(file);
            assertSameClip(t, o.document().timeline());
            assertFalse(o.isDirty());
            assertFalse(o.canUndo(), "opening is no edit");
        } finally {
            o.close();
        }
    }

    @Test
    void aProjectWithoutAClipOpensWithANewEmptyOne() throws Exception {
        makeClip();
        Path file = dir.resolve("old.posegen");
        model.loader().saveProject(file);
        ObjectNode root = (ObjectNode) Json.read(file);
        root.remove("clip"); // as projects were written before the timeline
        Files.write(file, Json.bytes(root));
        model.loader().openProject(file);
        assertEquals(0, model.document().timeline().keyCount());
        assertEquals(Timeline.DEFAULT_FPS, model.document().timeline().fps(), 0);
        Path again = dir.resolve("again.posegen");
        model.loader().saveProject(again);
        assertFalse(Json.read(again).has("clip"), "an empty new clip is not written");
    }

    @Test
    void aBadClipInAProjectIsRefusedNamingTheFileAndTheKey() throws Exception {
        makeClip();
        Path file = dir.resolve("bad.posegen");
        model.loader().saveProject(file);
        ObjectNode root = (ObjectNode) Json.read(file);
        ((ObjectNode) root.get("clip").get("keys").get(1)).put("time", 0.1);
        Files.write(file, Json.bytes(root));
        InputException e = assertThrows(InputException.class, () -> model.loader().openProject(file));
        assertTrue(e.getMessage().contains("bad.posegen") && e.getMessage().contains("keys[1]"), e.getMessage());
        assertEquals(2, model.document().timeline().keyCount(), "nothing changed");
    }

    @Test
    void aClipSavedFromTheEditorIsAClipFileThatPlaysTheSame() throws Exception {
        Timeline t = makeClip();
        ClipOperations clips = new ClipOperations(model);
        Path file = dir.resolve("wave.json");
        clips.saveClip(file);
        Clip read = ClipIO.read(file);
        assertEquals(0, read.keys().get(0).time(), 0, "the first key held from 0");
        assertEquals(3, read.keys().size());
        JsonNode first = Json.read(file).get("keys").get(0);
        assertEquals("step", first.get("ease").asText());

        clips.newClip("x");
        assertEquals(0, model.document().timeline().keyCount());
        assertThrows(IllegalStateException.class, () -> clips.saveClip(dir.resolve("empty.json")));
        clips.openClip(file);
        assertEquals("Undo Open clip wave.json", model.undoName());
        Timeline opened = model.document().timeline();
        assertEquals(t.fps(), opened.fps(), 0);
        assertTrue(opened.loop());
        model.undo();
        assertNull(model.document().timeline().toClip(), "undo brings back the new empty clip");

        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"no-such-pose\"}]}");
        InputException e = assertThrows(InputException.class, () -> clips.openClip(bad));
        assertTrue(e.getMessage().contains("keys[0]") && e.getMessage().contains("no-such-pose"), e.getMessage());
    }
}
