package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;

import org.junit.jupiter.api.Test;
import org.posegen.animation.ResolvedClip;
import org.posegen.export.ExportFormat;
import org.posegen.export.ExportJob;
import org.posegen.io.ClipIO;
import org.posegen.io.InputException;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.Unwritable;

/**
 * File ▸ Export for Engines without Swing: the clips offered, the files written being exactly what
 * the export command's code writes for the same character and clips, a cancel keeping the old set,
 * and bad clips and outputs refused with the file named before anything is written.
 */
class EngineExportTest extends PoseDocumentTestBase {
    private Path clipFolder() throws Exception {
        Path f = Files.createDirectories(dir.resolve("clips"));
        Files.writeString(f.resolve("nod.json"), """
                {"name": "nod", "fps": 12, "keys": [
                  {"time": 0, "angles": {"head": 90}},
                  {"time": 0.5, "angles": {"head": 110}, "ease": "linear"}]}""");
        return f;
    }

    private void keyTheTimeline() {
        ClipOperations clips = new ClipOperations(model);
        clips.addKey(0);
        model.posing().rotateBone(model.rig().indexOf("upper_arm_l"), Math.toRadians(-40), false);
        clips.addKey(1);
        thread.drain();
    }

    @Test
    void offersTheEditedClipThenTheStoredOnes() throws Exception {
        Path clips = clipFolder();
        Files.writeString(clips.resolve("broken.json"), "{\"name\": ");
        assertEquals(List.of("broken", "nod"), List.copyOf(EngineExport.clipChoices(model, List.of(clips)).keySet()),
                "files are listed, not read; no edited clip without keys");
        keyTheTimeline();
        Map<String, Path> choices = EngineExport.clipChoices(model, List.of(clips, dir.resolve("absent")));
        assertEquals(List.of(EngineExport.EDITED_CLIP, "broken", "nod"), List.copyOf(choices.keySet()));
        InputException e = assertThrows(InputException.class, () -> new EngineExport(model, ExportFormat.GLB,
                Map.of("broken", choices.get("broken")), 4, dir.resolve("hero.glb")));
        assertTrue(e.getMessage().startsWith(clips.resolve("broken.json").toString()), e.getMessage());
        assertFalse(Files.exists(dir.resolve("hero.glb")), "nothing written");
    }

    @Test
    void writesWhatTheExportCommandsCodeWrites() throws Exception {
        Path clips = clipFolder();
        keyTheTimeline();
        model.posing().rotateBone(model.rig().indexOf("head"), Math.toRadians(15), false);
        thread.drain();
        Map<String, Path> chosen = new LinkedHashMap<>();
        chosen.put(EngineExport.EDITED_CLIP, null);
        chosen.put("nod", clips.resolve("nod.json"));
        for (ExportFormat f : ExportFormat.values()) {
            Path out = dir.resolve("editor/hero");
            Files.createDirectories(out.getParent());
            List<Path> written = new EngineExport(model, f, chosen, 3, out).run(() -> false);
            assertEquals(f.files(out), written);

            // the same character, pose and clips, exported as the command does
            RiggedCharacter c = RiggedCharacter.bind(model.picture(), model.rig(), model.settings());
            model.pose().applyTo(c.skeleton());
            List<ResolvedClip> resolved = ClipIO.resolveAll(new ArrayList<>(chosen.values()),
                    List.of(model.document().timeline().toClip(), ClipIO.read(clips.resolve("nod.json"))), model.rig());
            Path ref = dir.resolve("command/hero");
            Files.createDirectories(ref.getParent());
            List<Path> expected = f.write(new ExportJob(c, "current", resolved, 3), ref);
            for (int i = 0; i < written.size(); i++) {
                assertArrayEquals(Files.readAllBytes(expected.get(i)), Files.readAllBytes(written.get(i)),
                        f + ": " + written.get(i).getFileName() + " is the command's file");
            }
        }
    }

    @Test
    void withBodyPartsOnEachPartOfTheMapInUseIsItsOwnSlot() throws Exception {
        model.parts().setOn(true);
        thread.awaitParts(model);
        model.setMode(org.posegen.editor.document.Mode.FIT);
        int head = model.parts().map().groups().partOf(model.rig().indexOf("head"));
        model.parts().beginBrush(head);
        model.parts().brushDab(200, 150, 8); // a hand edit: the torso under it goes to the head
        model.parts().endBrush();
        model.setMode(org.posegen.editor.document.Mode.POSE);
        model.bindNow();
        Path out = dir.resolve("parts.json");
        new EngineExport(model, ExportFormat.SPINE, Map.of(), 4, out).run(() -> false);
        var json = org.posegen.io.Json.read(out);
        List<String> slots = new ArrayList<>();
        json.get("slots").forEach(n -> slots.add(n.get("name").asText()));
        assertEquals(model.parts().map().partCount(), slots.size(), "one slot per part: " + slots);
        assertTrue(slots.contains("torso"), slots.toString());

        // the same as the export command's code with the parts of the same (edited) map
        RiggedCharacter c = RiggedCharacter.bind(model.picture(), model.rig(), model.settings());
        model.pose().applyTo(c.skeleton());
        Path ref = Files.createDirectories(dir.resolve("command")).resolve("parts.json");
        ExportFormat.SPINE.write(new ExportJob(c, "current", List.of(), 4,
                org.posegen.parts.PartedCharacter.of(c, model.parts().map())), ref);
        assertArrayEquals(Files.readAllBytes(ref), Files.readAllBytes(out));
    }

    @Test
    void aCancelKeepsTheOldFiles() throws Exception {
        Path out = dir.resolve("hero.gltf");
        EngineExport first = new EngineExport(model, ExportFormat.GLTF, Map.of(), 4, out);
        List<Path> files = first.run(() -> false);
        List<byte[]> old = new ArrayList<>();
        for (Path p : files) {
            old.add(Files.readAllBytes(p));
        }
        model.posing().rotateBone(model.rig().indexOf("head"), Math.toRadians(30), false);
        thread.drain();
        EngineExport second = new EngineExport(model, ExportFormat.GLTF, Map.of(), 4, out);
        assertTrue(second.wouldOverwrite());
        assertThrows(CancellationException.class, () -> second.run(() -> true));
        for (int i = 0; i < files.size(); i++) {
            assertArrayEquals(old.get(i), Files.readAllBytes(files.get(i)), files.get(i).getFileName() + " is the old one");
        }
        try (var s = Files.list(dir)) {
            assertTrue(s.noneMatch(p -> p.getFileName().toString().startsWith(".posegen-")), "no temporary file left");
        }
    }

    @Test
    void refusesOutputsThatAreInputsOrCannotBeWritten() throws Exception {
        Path picture = model.document().picturePath();
        // Spine's texture is X.png: with X.json beside the picture, it would replace the picture
        InputException e = assertThrows(InputException.class, () -> new EngineExport(model, ExportFormat.SPINE, Map.of(), 4,
                picture.resolveSibling("biped.json")));
        assertTrue(e.getMessage().contains("is also an input"), e.getMessage());
        Path clips = clipFolder();
        e = assertThrows(InputException.class, () -> new EngineExport(model, ExportFormat.SPINE,
                Map.of("nod", clips.resolve("nod.json")), 4, clips.resolve("nod")));
        assertTrue(e.getMessage().startsWith(clips.resolve("nod.json").toString()) && e.getMessage().contains("is also an input"),
                e.getMessage());
        Path ro = Unwritable.folder(dir);
        try {
            e = assertThrows(InputException.class, () -> new EngineExport(model, ExportFormat.GLB, Map.of(), 4,
                    ro.resolve("x")).run(null));
            assertTrue(e.getMessage().startsWith(ro.resolve("x.glb").toString())
                    && (e.getMessage().contains("not writable") || e.getMessage().contains("permission denied")), e.getMessage());
        } finally {
            Unwritable.restore(ro);
        }
        Map<String, Path> edited = new java.util.HashMap<>();
        edited.put(EngineExport.EDITED_CLIP, null);
        assertThrows(IllegalArgumentException.class, () -> new EngineExport(model, ExportFormat.GLB, edited, 4,
                dir.resolve("x")).run(null), "the edited clip has no keys");
    }
}
