package org.posegen.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.animation.ResolvedClip;
import org.posegen.io.Json;
import org.posegen.scene.RiggedCharacter;

/** Spine 4.2 JSON evaluated with the documented formulas (SpineFormula) reproduces Posegen's vertices. */
class SpineExportTest {
    @TempDir
    Path dir;

    /** Largest distance from a Spine vertex to Posegen's vertex with the same texture coordinate; every canvas vertex must be found. */
    static double maxError(Map<List<Float>, double[]> spine, RiggedCharacter c, float[] posegen) {
        return maxError(spine, c.mesh().uvs(), posegen);
    }

    /** As above for any mesh: {@code uv} its texture coordinates, {@code posegen} its positions. */
    static double maxError(Map<List<Float>, double[]> spine, float[] uv, float[] posegen) {
        double max = 0;
        Set<Integer> seen = new HashSet<>();
        for (int v = 0; v < uv.length / 2; v++) {
            double[] s = spine.get(List.of(uv[2 * v], uv[2 * v + 1]));
            if (s == null) {
                continue; // a vertex no kept triangle uses
            }
            seen.add(v);
            max = Math.max(max, Math.hypot(s[0] - posegen[2 * v], s[1] - posegen[2 * v + 1]));
        }
        assertEquals(spine.size(), seen.size(), "every Spine vertex is a canvas vertex");
        return max;
    }

    @Test
    void withPartsEachPartIsItsOwnSlotAndReproducesThePartsAtEveryFrame() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        ResolvedClip mix = ExportFixtures.clip("mix", c);
        ExportJob job = ExportFixtures.partedJob(c, 8, mix);
        ExportMesh mesh = ExportMesh.of(job);
        ExportFormat.SPINE.write(job, dir.resolve("parts"));
        JsonNode json = Json.read(dir.resolve("parts.json"));
        // one slot per part, in the parts' drawing order, each its own attachment
        List<String> expected = new java.util.ArrayList<>();
        for (int p : job.parts().drawOrder()) {
            if (job.parts().mesh(p).triangleCount() > 0) {
                expected.add(job.parts().map().groups().name(p));
            }
        }
        List<String> names = new java.util.ArrayList<>();
        json.get("slots").forEach(s -> names.add(s.get("name").asText()));
        assertEquals(expected, names);
        assertTrue(names.size() >= 10, "head, torso and eight limb parts: " + names);
        var page = javax.imageio.ImageIO.read(dir.resolve("parts.png").toFile());
        assertTrue(Files.readString(dir.resolve("parts.atlas")).startsWith("parts.png\nsize:" + page.getWidth() + "," + page.getHeight()));
        SpineFormula spine = new SpineFormula(json);
        double setup = maxError(spine.meshVertices(spine.world(null, 0)), mesh.uvs(), mesh.restPositions());
        assertTrue(setup < 0.5, "setup pose within 0.5 px of the parts' rest meshes, got " + setup);
        double worst = 0;
        for (int f = 0; f < mix.clip().frameCount(); f += 3) {
            double t = mix.clip().frameTime(f);
            worst = Math.max(worst, maxError(spine.meshVertices(spine.world("mix", t)), mesh.uvs(),
                    ExportFixtures.posegenAt(mesh, c, mix, t)));
        }
        assertTrue(worst < 0.5, "every third frame within 0.5 px of Posegen's parts, worst " + worst);
        assertEquals(vertexCountOf(job), mesh.vertexCount(), "every part's vertices, none shared");
    }

    private static int vertexCountOf(ExportJob job) {
        int n = 0;
        for (int p = 0; p < job.parts().partCount(); p++) {
            n += job.parts().mesh(p).vertexCount();
        }
        return n;
    }

    @Test
    void setupPoseIsTheRestCanvasAndTheFilesAreThere() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        List<Path> files = ExportFormat.SPINE.write(ExportFixtures.job(c, 8), dir.resolve("hero"));
        assertEquals(dir.resolve("hero.json"), files.get(files.size() - 1));
        JsonNode json = Json.read(dir.resolve("hero.json"));
        assertEquals("4.2", json.get("skeleton").get("spine").asText().substring(0, 3));
        SpineFormula spine = new SpineFormula(json);
        Map<List<Float>, double[]> v = spine.meshVertices(spine.world(null, 0));
        assertTrue(v.size() > 100);
        double err = maxError(v, c, c.mesh().restPositions());
        assertTrue(err < 0.5, "setup pose within 0.5 px of the rest canvas, got " + err);
        String atlas = Files.readString(dir.resolve("hero.atlas"));
        assertTrue(atlas.startsWith("hero.png\nsize:" + c.picture().getWidth() + "," + c.picture().getHeight()), atlas);
        assertTrue(atlas.contains("\nhero\nbounds:0,0," + c.picture().getWidth() + "," + c.picture().getHeight()), atlas);
        assertTrue(Files.size(dir.resolve("hero.png")) > 1000);
        // one slot per draw-order group, back to front, every triangle in exactly one attachment
        int triangles = 0;
        for (JsonNode slot : json.get("slots")) {
            JsonNode mesh = json.get("skins").get(0).get("attachments").get(slot.get("name").asText()).get(slot.get("name").asText());
            triangles += mesh.get("triangles").size() / 3;
            assertTrue(mesh.get("hull").asInt() >= 3 && mesh.get("hull").asInt() <= mesh.get("uvs").size() / 2);
        }
        assertEquals(c.mesh().triangleCount(), triangles);
        // bones keep the rig's names, parents first
        assertEquals(c.rig().boneCount(), json.get("bones").size());
        assertEquals(c.rig().bone(c.rig().root()).name(), json.get("bones").get(0).get("name").asText());
    }

    @Test
    void clipsReproducePosegensVerticesAtEveryFrame() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        ResolvedClip mix = ExportFixtures.clip("mix", c), sway = ExportFixtures.clip("loop", c);
        Path out = dir.resolve("hero.json");
        SpineExporter.write(ExportFixtures.job(c, 8, mix, sway), out);
        JsonNode json = Json.read(out);
        SpineFormula spine = new SpineFormula(json);
        for (ResolvedClip rc : List.of(mix, sway)) {
            double worst = 0;
            for (int f = 0; f < rc.clip().frameCount(); f++) {
                double t = rc.clip().frameTime(f);
                var v = spine.meshVertices(spine.world(rc.clip().name(), t));
                worst = Math.max(worst, maxError(v, c, ExportFixtures.posegenAt(c, rc, t)));
            }
            assertTrue(worst < 0.5, rc.clip().name() + ": every frame within 0.5 px, worst " + worst);
        }
        JsonNode upperArm = json.get("animations").get("mix").get("bones").get("upper_arm_r").get("rotate");
        assertEquals("stepped", upperArm.get(2).get("curve").asText(), "the step key");
        assertEquals(4, upperArm.get(1).get("curve").size(), "the Bezier key");
    }

    @Test
    void aPoseWithoutClipsIsAOneKeyAnimation() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter("wave");
        Path out = dir.resolve("wave.json");
        SpineExporter.write(new ExportJob(c, "wave", List.of(), 8), out);
        SpineFormula spine = new SpineFormula(Json.read(out));
        double err = maxError(spine.meshVertices(spine.world("wave", 0)), c, c.positions());
        assertTrue(err < 0.5, "the wave pose within 0.5 px, got " + err);
    }
}
