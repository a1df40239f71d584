package org.posegen.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.Json;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.NodeTools;

/** The Khronos glTF-Validator (npm gltf-validator, run by src/test/js/validate.js) on the exports: 0 errors, 0 warnings. */
class GltfValidatorTest {
    @TempDir
    Path dir;

    @BeforeEach
    void needValidator() {
        NodeTools.assumeModule("gltf-validator");
    }

    @Test
    void exportsHaveNoErrorsAndNoWarnings() throws Exception {
        List<String> files = new ArrayList<>();
        RiggedCharacter hero = ExportFixtures.defaultCharacter();
        files.add(last(GltfExporter.writeGltf(ExportFixtures.job(hero, 4), dir.resolve("hero.gltf"))));
        files.add(last(GltfExporter.writeGlb(ExportFixtures.job(hero, 4), dir.resolve("hero.glb"))));
        RiggedCharacter wave = ExportFixtures.defaultCharacter("wave");
        files.add(last(GltfExporter.writeGltf(ExportFixtures.job(wave, 8), dir.resolve("wave 8 influences.gltf"))));
        var clips = new org.posegen.animation.ResolvedClip[]{ExportFixtures.clip("mix", hero), ExportFixtures.clip("loop", hero)};
        files.add(last(GltfExporter.writeGltf(ExportFixtures.job(hero, 8, clips), dir.resolve("clips.gltf"))));
        files.add(last(GltfExporter.writeGlb(ExportFixtures.job(hero, 4, clips), dir.resolve("clips.glb"))));
        files.add(last(GltfExporter.writeGlb(new ExportJob(hero, null, ShippedClipsExportTest.shippedClips(hero), 4),
                dir.resolve("shipped clips.glb"))));
        files.add(last(GltfExporter.writeGlb(ExportFixtures.partedJob(hero, 4, clips), dir.resolve("parts.glb"))));
        RiggedCharacter biped = ExportFixtures.testBiped();
        files.add(last(GltfExporter.writeGltf(ExportFixtures.partedJob(biped, 4), dir.resolve("biped parts.gltf"))));
        files.add(last(GltfExporter.writeGlb(ExportFixtures.job(biped, 1), dir.resolve("biped1.glb"))));
        files.add(last(GltfExporter.writeGlb(ExportFixtures.job(biped, 16), dir.resolve("biped16.glb"))));
        validate(files);
    }

    @Test
    void theValidatorRunReportsABrokenFile() throws Exception {
        // the harness itself: a non-unit rotation must come back as an error, so a clean report means something
        Path out = dir.resolve("broken.gltf");
        GltfExporter.writeGltf(ExportFixtures.job(ExportFixtures.testBiped(), 4), out);
        var json = (com.fasterxml.jackson.databind.node.ObjectNode) Json.read(out);
        var rotation = (com.fasterxml.jackson.databind.node.ArrayNode) json.get("nodes").get(0).get("rotation");
        rotation.set(3, 2.0);
        java.nio.file.Files.write(out, Json.bytes(json));
        String line = NodeTools.run("validate.js", List.of(out.toString()), 120).strip();
        JsonNode r = Json.mapper().readTree(line);
        assertTrue(r.get("errors").asInt() > 0, "the validator flags a non-unit quaternion: " + line);
    }

    /** Runs the validator on the files and asserts a clean report for each. */
    static void validate(List<String> files) throws Exception {
        String out = NodeTools.run("validate.js", files, 120);
        int reports = 0;
        for (String line : out.strip().split("\n")) {
            JsonNode r = Json.mapper().readTree(line);
            reports++;
            StringBuilder issues = new StringBuilder();
            for (JsonNode m : r.get("messages")) {
                if (m.get("severity").asInt() <= 1) { // 0 error, 1 warning
                    issues.append("\n  ").append(m.get("code").asText()).append(' ').append(m.get("pointer").asText())
                            .append(": ").append(m.get("message").asText());
                }
            }
            String file = r.get("file").asText();
            assertEquals(0, r.get("errors").asInt(), file + issues);
            assertEquals(0, r.get("warnings").asInt(), file + issues);
        }
        assertEquals(files.size(), reports, "one report per file");
        assertTrue(reports > 0);
    }

    private static String last(List<Path> files) {
        return files.get(files.size() - 1).toString();
    }
}
