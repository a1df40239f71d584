package org.posegen.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.animation.ResolvedClip;
import org.posegen.io.Json;
import org.posegen.scene.RiggedCharacter;

/** DragonBones 5.5 JSON evaluated with the documented formulas (DragonBonesFormula) reproduces Posegen's vertices. */
class DragonBonesExportTest {
    @TempDir
    Path dir;

    @Test
    void setupPoseIsTheRestCanvasAndTheFilesAreThere() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        List<Path> files = ExportFormat.DRAGONBONES.write(ExportFixtures.job(c, 8), dir.resolve("hero"));
        assertEquals(List.of(dir.resolve("hero_tex.png"), dir.resolve("hero_tex.json"), dir.resolve("hero_ske.json")), files);
        DragonBonesFormula db = new DragonBonesFormula(Json.read(dir.resolve("hero_ske.json")));
        double err = SpineExportTest.maxError(db.meshVertices(db.global(null, 0)), c, c.mesh().restPositions());
        assertTrue(err < 0.5, "setup within 0.5 px of the rest canvas, got " + err);
        JsonNode tex = Json.read(dir.resolve("hero_tex.json"));
        assertEquals("hero_tex.png", tex.get("imagePath").asText());
        JsonNode sub = tex.get("SubTexture").get(0);
        assertEquals(c.picture().getWidth(), sub.get("width").asInt());
        assertEquals(c.picture().getHeight(), sub.get("height").asInt());
        assertTrue(Files.size(dir.resolve("hero_tex.png")) > 1000);
    }

    @Test
    void clipsReproducePosegensVerticesAtEveryFrame() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        ResolvedClip mix = ExportFixtures.clip("mix", c), sway = ExportFixtures.clip("loop", c);
        Path out = dir.resolve("hero_ske.json");
        DragonBonesExporter.write(ExportFixtures.job(c, 8, mix, sway), out);
        JsonNode ske = Json.read(out);
        DragonBonesFormula db = new DragonBonesFormula(ske);
        for (ResolvedClip rc : List.of(mix, sway)) {
            double worst = 0;
            for (int f = 0; f < rc.clip().frameCount(); f++) {
                double t = rc.clip().frameTime(f);
                worst = Math.max(worst, SpineExportTest.maxError(db.meshVertices(db.global(rc.clip().name(), t)), c,
                        ExportFixtures.posegenAt(c, rc, t)));
            }
            assertTrue(worst < 0.5, rc.clip().name() + ": every frame within 0.5 px, worst " + worst);
        }
        JsonNode anims = ske.get("armature").get(0).get("animation");
        assertEquals(1, anims.get(0).get("playTimes").asInt(), "mix plays once");
        assertEquals(120, ske.get("armature").get(0).get("frameRate").asInt(), "24 and 10 fps clips share 120 fps frames");
        assertEquals(360, anims.get(0).get("duration").asInt(), "3 s at 120 fps");
        assertEquals(0, anims.get(1).get("playTimes").asInt(), "sway loops");
    }

    @Test
    void withPartsEachPartIsItsOwnSlotAndReproducesThePartsAtEveryFrame() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        ResolvedClip sway = ExportFixtures.clip("loop", c);
        ExportJob job = ExportFixtures.partedJob(c, 8, sway);
        ExportMesh mesh = ExportMesh.of(job);
        Path out = dir.resolve("parts_ske.json");
        DragonBonesExporter.write(job, out);
        JsonNode arm = Json.read(out).get("armature").get(0);
        assertEquals(mesh.slots().size(), arm.get("slot").size());
        for (int i = 0; i < mesh.slots().size(); i++) {
            assertEquals(mesh.slots().get(i).name(), arm.get("slot").get(i).get("name").asText(), "slot " + i + " in draw order");
        }
        JsonNode sub = Json.read(dir.resolve("parts_tex.json")).get("SubTexture").get(0);
        var page = javax.imageio.ImageIO.read(dir.resolve("parts_tex.png").toFile());
        assertEquals(page.getWidth(), sub.get("width").asInt());
        assertEquals(page.getHeight(), sub.get("height").asInt());
        DragonBonesFormula db = new DragonBonesFormula(Json.read(out));
        double setup = SpineExportTest.maxError(db.meshVertices(db.global(null, 0)), mesh.uvs(), mesh.restPositions());
        assertTrue(setup < 0.5, "setup within 0.5 px of the parts' rest meshes, got " + setup);
        double worst = 0;
        for (int f = 0; f < sway.clip().frameCount(); f++) {
            double t = sway.clip().frameTime(f);
            worst = Math.max(worst, SpineExportTest.maxError(db.meshVertices(db.global(sway.clip().name(), t)), mesh.uvs(),
                    ExportFixtures.posegenAt(mesh, c, sway, t)));
        }
        assertTrue(worst < 0.5, "every frame within 0.5 px of Posegen's parts, worst " + worst);
    }

    @Test
    void aPoseWithoutClipsIsAOneFrameAnimation() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter("wave");
        Path out = dir.resolve("wave_ske.json");
        DragonBonesExporter.write(new ExportJob(c, "wave", List.of(), 8), out);
        DragonBonesFormula db = new DragonBonesFormula(Json.read(out));
        double err = SpineExportTest.maxError(db.meshVertices(db.global("wave", 0)), c, c.positions());
        assertTrue(err < 0.5, "the wave pose within 0.5 px, got " + err);
    }
}
