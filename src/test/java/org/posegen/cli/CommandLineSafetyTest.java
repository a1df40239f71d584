package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.testutil.GlTestSupport;

/** The command line never destroys an input, checks outputs first, and says everything in one line. */
class CommandLineSafetyTest {
    @TempDir
    Path dir;
    CliFixture cli;

    @BeforeEach
    void setUp() {
        cli = new CliFixture(dir);
    }

    private void assertOneLine(int exit, String needle) {
        assertEquals(exit, cli.exit, cli.err);
        String line = cli.err.strip();
        assertFalse(line.contains("\n") || line.contains("\tat ") || line.contains("Exception"), line);
        assertTrue(line.contains(needle), "says '" + needle + "': " + line);
    }

    /** A usage error: exit 2, the reason (usage help may follow), no stack trace. */
    private void assertUsageError(String needle) {
        assertEquals(2, cli.exit, cli.err);
        assertFalse(cli.err.contains("\tat ") || cli.err.contains("Exception"), cli.err);
        assertTrue(cli.err.contains(needle), "says '" + needle + "': " + cli.err);
    }

    @Test
    void inputsAreNeverOverwritten() throws Exception {
        byte[] picture = Files.readAllBytes(cli.picture), rig = Files.readAllBytes(cli.rig);
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", cli.picture.toString());
        assertOneLine(1, "is also an input");
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", cli.rig.toString());
        assertOneLine(1, "must end in .csv");
        Path csvRig = Files.copy(cli.rig, dir.resolve("rig.csv"));
        cli.run("weights", "--image", cli.picture.toString(), "--rig", csvRig.toString(), "--out", csvRig.toString());
        assertOneLine(1, "is also an input");
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--to", "wave", "--frames", "3",
                "--out", cli.picture.toString());
        assertOneLine(1, "is also an input");
        cli.run("parts", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", cli.picture.toString());
        assertOneLine(1, "is also an input");
        cli.run("pose", "--rig", cli.rig.toString(), "--pose", "wave", "--out", cli.rig.toString());
        assertOneLine(1, "is also an input");
        assertArrayEquals(picture, Files.readAllBytes(cli.picture));
        assertArrayEquals(rig, Files.readAllBytes(cli.rig));
    }

    @Test
    void theStoredPosesAClipReadsAreNeverOverwritten() throws Exception {
        String pose = "{\"name\": \"mine\", \"angles\": {\"upper_arm_r\": 40.0}}";
        Path poseFile = Files.writeString(dir.resolve("mine.json"), pose);
        Path clip = Files.writeString(dir.resolve("clip.json"), "{\"name\": \"c\", \"fps\": 4, \"keys\": ["
                + "{\"time\": 0, \"pose\": \"mine.json\"}, {\"time\": 1, \"pose\": \"mine.json\"}]}");
        // the sprite sheet's atlas beside mine.png would be mine.json, the pose the clip's keys read
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--clip", clip.toString(),
                "--sheet", "--out", dir.resolve("mine.png").toString());
        assertOneLine(1, "is also an input");
        cli.run("export", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--clip", clip.toString(),
                "--format", "spine", "--out", poseFile.toString());
        assertOneLine(1, "is also an input");
        assertEquals(pose, Files.readString(poseFile), "the pose file is untouched");
        assertFalse(Files.exists(dir.resolve("mine.png")), "nothing written");
    }

    @Test
    void outputsWithTheWrongExtensionAreRefused() throws Exception {
        Path json = Files.writeString(dir.resolve("a.rig.json"), "{}");
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", json.toString());
        assertOneLine(1, "must end in .png");
        assertEquals("{}", Files.readString(json));
    }

    @Test
    void renderChecksItsOutputBeforeRendering() {
        Path out = dir.resolve("no-folder/o.png");
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", out.toString());
        assertOneLine(1, "folder " + out.getParent() + " does not exist"); // said before any GL is asked for
    }

    @Test
    void aMistypedCommandIsNamed() {
        cli.run("rendr", "--out", "x");
        assertOneLine(2, "unknown command 'rendr'; did you mean render?");
        cli.run("weigths");
        assertOneLine(2, "did you mean weights?");
    }

    @Test
    void pipesAreRefusedNotWaitedOn() throws Exception {
        Path fifo = dir.resolve("fifo.png");
        assertEquals(0, new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor());
        cli.run("weights", "--image", fifo.toString(), "--rig", cli.rig.toString(), "--out", dir.resolve("w.csv").toString());
        assertOneLine(1, "is a pipe (FIFO)");
        cli.run("weights", "--image", cli.picture.toString(), "--rig", fifo.toString(), "--out", dir.resolve("w.csv").toString());
        assertOneLine(1, "is a pipe (FIFO)");
        assertFalse(Files.exists(dir.resolve("w.csv")));
    }

    @Test
    void commandsRunWithAStaleDisplay() throws Exception {
        Path csv = dir.resolve("w.csv");
        SubprocessCli r = SubprocessCli.run(Map.of("DISPLAY", ":55"), List.of(), "weights", "--image", cli.picture.toString(),
                "--rig", cli.rig.toString(), "--cell", "20", "--out", csv.toString());
        assertEquals(0, r.exit, r.err);
        assertTrue(Files.size(csv) > 0);
        SubprocessCli e = SubprocessCli.run(Map.of("DISPLAY", ":55"), List.of(), "render", "--image", cli.picture.toString(),
                "--rig", cli.rig.toString(), "--out", dir.resolve("o.png").toString());
        assertEquals(1, e.exit, e.err);
        assertEquals(1, e.err.strip().lines().count(), e.err);
        assertTrue(e.err.startsWith("posegen: cannot render"), e.err);
    }

    @Test
    void outOfMemoryIsSaidAsSuch() throws Exception {
        SubprocessCli r = SubprocessCli.run(Map.of(), List.of("-Xmx48m", "-Xms16m"), "weights", "--image",
                cli.picture.toString(), "--rig", cli.rig.toString(), "--cell", "0.5", "--no-trim", "--out",
                dir.resolve("w.csv").toString());
        assertEquals(1, r.exit, r.err);
        assertEquals(1, r.err.strip().lines().count(), r.err);
        assertTrue(r.err.contains("out of memory") && r.err.contains("-Xmx"), r.err);
        assertFalse(Files.exists(dir.resolve("w.csv")));
    }

    /** A valid 8000 x 8000 grey PNG of a few kilobytes (all black), written without decoding anything. */
    static Path hugeBlankPng(Path file) throws Exception {
        int w = 8000, h = 8000;
        java.io.ByteArrayOutputStream idat = new java.io.ByteArrayOutputStream();
        try (var z = new java.util.zip.DeflaterOutputStream(idat, new java.util.zip.Deflater(9))) {
            byte[] row = new byte[w + 1]; // filter byte 0, then black pixels
            for (int y = 0; y < h; y++) {
                z.write(row);
            }
        }
        java.io.ByteArrayOutputStream png = new java.io.ByteArrayOutputStream();
        png.write(new byte[]{(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10});
        java.nio.ByteBuffer ihdr = java.nio.ByteBuffer.allocate(13).putInt(w).putInt(h).put((byte) 8).put((byte) 0)
                .put((byte) 0).put((byte) 0).put((byte) 0);
        chunk(png, "IHDR", ihdr.array());
        chunk(png, "IDAT", idat.toByteArray());
        chunk(png, "IEND", new byte[0]);
        return Files.write(file, png.toByteArray());
    }

    private static void chunk(java.io.ByteArrayOutputStream out, String type, byte[] data) throws Exception {
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        byte[] t = type.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        crc.update(t);
        crc.update(data);
        out.write(java.nio.ByteBuffer.allocate(4).putInt(data.length).array());
        out.write(t);
        out.write(data);
        out.write(java.nio.ByteBuffer.allocate(4).putInt((int) crc.getValue()).array());
    }

    @Test
    void aPictureTooLargeForTheMemoryIsNotCalledCorrupt() throws Exception {
        Path big = hugeBlankPng(dir.resolve("big.png"));
        assertTrue(Files.size(big) < 1_000_000);
        SubprocessCli r = SubprocessCli.run(Map.of(), List.of("-Xmx150m", "-Xms16m"), "weights", "--image", big.toString(),
                "--rig", cli.rig.toString(), "--out", dir.resolve("w.csv").toString());
        assertEquals(1, r.exit, r.err);
        assertEquals(1, r.err.strip().lines().count(), r.err);
        assertFalse(r.err.contains("corrupt"), r.err);
        assertTrue(r.err.contains("out of memory") && r.err.contains("-Xmx"), r.err);
    }

    @Test
    void aShorterAnimationLeavesOnlyItsOwnFrames() throws Exception {
        GlTestSupport.assumeGl();
        Path frames = dir.resolve("frames");
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--to", "wave", "--frames", "6",
                "--out", frames.toString());
        assertEquals(0, cli.exit, cli.err);
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--to", "wave", "--frames", "3",
                "--out", frames.toString());
        assertEquals(0, cli.exit, cli.err);
        try (Stream<Path> s = Files.list(frames)) {
            assertEquals(List.of("frame_0001.png", "frame_0002.png", "frame_0003.png"),
                    s.map(p -> p.getFileName().toString()).sorted().toList());
        }
    }

    /** A frames folder may hold an input under a frame's name: the run would replace or delete it. */
    @Test
    void framesNeverReplaceOrRemoveAnInputInTheirFolder() throws Exception {
        Path frames = Files.createDirectories(dir.resolve("frames"));
        Path inFolder = Files.copy(cli.picture, frames.resolve("frame_0002.png"));
        Path stale = Files.copy(cli.picture, frames.resolve("walk_0030.png"));
        byte[] picture = Files.readAllBytes(cli.picture);
        cli.run("animate", "--image", inFolder.toString(), "--rig", cli.rig.toString(), "--to", "wave", "--frames", "3",
                "--out", frames.toString());
        assertOneLine(1, "is also an input");
        cli.run("animate", "--image", stale.toString(), "--rig", cli.rig.toString(), "--clip", "walk", "--out", frames.toString());
        assertOneLine(1, "is also an input");
        Path link = frames.resolve("frame_0001.png");
        Files.createLink(link, cli.picture); // a hard link to the input under a frame's name
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--to", "wave", "--frames", "3",
                "--out", frames.toString());
        assertOneLine(1, "is also an input");
        assertArrayEquals(picture, Files.readAllBytes(inFolder));
        assertArrayEquals(picture, Files.readAllBytes(stale));
        assertArrayEquals(picture, Files.readAllBytes(cli.picture));
    }

    /** A prefix refused as a usage error leaves the disk as it was (no output folder made). */
    @Test
    void aRefusedPrefixCreatesNoFolder() {
        Path frames = dir.resolve("never");
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--to", "wave", "--frames", "3",
                "--prefix", "../escaped", "--out", frames.toString());
        assertUsageError("--prefix must be a plain file name part");
        assertFalse(Files.exists(frames), "no folder made for a refused run");
    }

    /** An empty --out names no file: refused instead of writing hidden files into the working folder. */
    @Test
    void anEmptyExportNameIsRefused() {
        cli.run("export", "--format", "glb", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", "");
        assertUsageError("--out must name a file");
    }
}
