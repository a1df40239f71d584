package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** ./posegen export: the files each format writes, and bad input or usage refused in one line with nothing written. */
class ExportCommandTest {
    @TempDir
    Path dir;
    CliFixture cli;

    @BeforeEach
    void setUp() {
        cli = new CliFixture(dir);
    }

    private String[] args(String format, Path out, String... more) {
        String[] base = {"export", "--format", format, "--image", cli.picture.toString(), "--rig", cli.rig.toString(),
                "--out", out.toString()};
        String[] all = new String[base.length + more.length];
        System.arraycopy(base, 0, all, 0, base.length);
        System.arraycopy(more, 0, all, base.length, more.length);
        return all;
    }

    @Test
    void gltfWritesTheMainFileAndItsBinaryAndPictureBeside() {
        cli.run(args("gltf", dir.resolve("hero.gltf")));
        assertEquals(0, cli.exit, cli.err);
        for (String f : new String[]{"hero.gltf", "hero.bin", "hero.png"}) {
            assertTrue(Files.isRegularFile(dir.resolve(f)), f);
            assertTrue(cli.out.contains(dir.resolve(f).toString()), "reports " + f + ": " + cli.out);
        }
    }

    @Test
    void partsAutoPutsEachPartInItsOwnSlotAndNoneKeepsTheDrawOrderGroups() throws IOException {
        cli.run(args("spine", dir.resolve("cut.json"), "--parts", "auto"));
        assertEquals(0, cli.exit, cli.err);
        var cut = org.posegen.io.Json.read(dir.resolve("cut.json")).get("slots");
        cli.run(args("spine", dir.resolve("whole.json"), "--parts", "none"));
        assertEquals(0, cli.exit, cli.err);
        var whole = org.posegen.io.Json.read(dir.resolve("whole.json")).get("slots");
        java.util.List<String> names = new java.util.ArrayList<>();
        cut.forEach(n -> names.add(n.get("name").asText()));
        assertTrue(names.contains("torso") && names.size() >= 10, "one slot per part: " + names);
        java.util.List<String> groups = new java.util.ArrayList<>();
        whole.forEach(n -> groups.add(n.get("name").asText()));
        assertFalse(groups.contains("torso"), "without parts the slots are the bones' draw-order groups: " + groups);
        cli.run(args("spine", dir.resolve("bad.json"), "--parts", "some"));
        assertEquals(2, cli.exit);
        assertTrue(cli.err.contains("expected auto or none"), cli.err);
    }

    @Test
    void glbIsOneFileAndTheExtensionIsAddedWhenMissing() throws IOException {
        cli.run(args("glb", dir.resolve("hero"), "--pose", "wave", "--max-influences", "8"));
        assertEquals(0, cli.exit, cli.err);
        byte[] glb = Files.readAllBytes(dir.resolve("hero.glb"));
        assertEquals('g', glb[0]);
        assertEquals('T', glb[2]);
        try (var files = Files.list(dir)) {
            assertEquals(3, files.count(), "the picture, the rig and hero.glb only");
        }
    }

    @Test
    void everyFormatWithClipsFromFiles() throws Exception {
        String mix = Path.of(getClass().getResource("/export/test-mix.json").toURI()).toString();
        String sway = Path.of(getClass().getResource("/export/test-loop.json").toURI()).toString();
        for (String format : new String[]{"gltf", "glb", "spine", "dragonbones"}) {
            cli.run(args(format, dir.resolve(format).resolve("hero"), "--clip", mix, "--clip", sway));
            assertEquals(1, cli.exit, "the folder does not exist yet: " + cli.err);
            Files.createDirectories(dir.resolve(format));
            cli.run(args(format, dir.resolve(format).resolve("hero"), "--clip", mix, "--clip", sway));
            assertEquals(0, cli.exit, format + ": " + cli.err);
        }
        String ske = Files.readString(dir.resolve("dragonbones").resolve("hero_ske.json"));
        assertTrue(ske.contains("\"name\":\"mix\"") && ske.contains("\"name\":\"sway\""), "both clips");
        cli.run(args("glb", dir.resolve("twice.glb"), "--clip", mix, "--clip", mix));
        assertOneLine(1, "test-mix.json", "already exported");
        cli.run(args("glb", dir.resolve("both.glb"), "--clip", mix, "--pose", "wave"));
        assertEquals(2, cli.exit, cli.err);
    }

    @Test
    void badUsage() {
        cli.run(args("fbx", dir.resolve("hero.fbx")));
        assertEquals(2, cli.exit);
        assertTrue(cli.err.contains("unknown format 'fbx'"), cli.err);
        cli.run(args("glb", dir.resolve("hero.glb"), "--max-influences", "0"));
        assertEquals(2, cli.exit);
        assertTrue(cli.err.contains("--max-influences must be 1 to 16"), cli.err);
        assertFalse(Files.exists(dir.resolve("hero.glb")));
    }

    @Test
    void badInputIsOneLineNamingTheFileAndWritesNothing() throws IOException {
        Path folder = dir.resolve("missing").resolve("hero.gltf");
        cli.run(args("gltf", folder));
        assertOneLine(1, folder.getParent().toString(), "does not exist");
        Path badRig = dir.resolve("bad.rig.json");
        Files.writeString(badRig, "{\"name\": \"x\", \"bones\": [}");
        Path out = dir.resolve("x.gltf");
        cli.run("export", "--format", "gltf", "--image", cli.picture.toString(), "--rig", badRig.toString(), "--out", out.toString());
        assertOneLine(1, badRig.toString(), "malformed JSON");
        assertFalse(Files.exists(out) || Files.exists(dir.resolve("x.bin")) || Files.exists(dir.resolve("x.png")));
    }

    private void assertOneLine(int exit, String names, String says) {
        assertEquals(exit, cli.exit, cli.err);
        String line = cli.err.strip();
        assertFalse(line.contains("\n") || line.contains("Exception"), line);
        assertTrue(line.contains(names) && line.contains(says), line);
    }
}
