package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Usage errors of the command line: an export --out that names no file (the root folder) or that is
 * named for another format, each a one-line message saying so.
 */
class ExportOutputNameTest {
    @TempDir
    Path dir;

    @Test
    void anOutputWithoutAFileNameIsAUsageError() {
        CliFixture cli = new CliFixture(dir);
        cli.run("export", "--format", "gltf", "--out", "/");
        assertEquals(2, cli.exit, cli.err);
        assertTrue(cli.err.contains("--out must name a file, got /"), cli.err);
        assertFalse(cli.err.contains("null"), cli.err);
    }

    @Test
    void anOutputNamedForAnotherFormatIsAUsageErrorAndWritesNothing() throws Exception {
        CliFixture cli = new CliFixture(dir);
        cli.run("export", "--format", "gltf", "--out", dir.resolve("hero.glb").toString());
        assertEquals(2, cli.exit, cli.err);
        assertTrue(cli.err.contains("hero.glb ends in .glb, but gltf writes hero.gltf"), cli.err);
        cli.run("export", "--format", "dragonbones", "--out", dir.resolve("hero.json").toString());
        assertEquals(2, cli.exit, cli.err);
        assertTrue(cli.err.contains("give hero or hero_ske.json"), cli.err);
        try (java.util.stream.Stream<Path> files = java.nio.file.Files.list(dir)) {
            assertEquals(List.of(), files.map(p -> p.getFileName().toString()).filter(n -> n.startsWith("hero")).toList(),
                    "nothing written");
        }
    }

    @Test
    void aUsageErrorIsOneLineSayingWhereTheOptionsAre() {
        CliFixture cli = new CliFixture(dir);
        cli.run("render", "--cell", "1e-300", "--out", dir.resolve("x.png").toString());
        assertEquals(2, cli.exit, cli.err);
        assertEquals(1, cli.err.strip().lines().count(), "one line, not the whole help: " + cli.err);
        assertTrue(cli.err.strip().endsWith("(see: posegen render --help)"), cli.err);
        cli.run("render", "--pos", "cheer", "--out", dir.resolve("x.png").toString());
        assertEquals(2, cli.exit, cli.err);
        assertTrue(cli.err.contains("did you mean --pose?"), cli.err);
    }
}
