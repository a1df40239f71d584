package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.animation.Clip;
import org.posegen.animation.ResolvedClip;
import org.posegen.skeleton.SkeletonData;

/**
 * Clip files written by a hostile or careless hand: every one is refused with one line naming the
 * clip file (and the key) and the problem, never an unchecked exception, an absurd frame rate or a
 * load that takes minutes; extreme but valid clips sample to finite angles.
 */
class ClipFileHostileInputTest {
    static final SkeletonData RIG = RigIO.read(Path.of("assets/character.rig.json"));
    static final List<Path> POSES = List.of(Path.of("poses").toAbsolutePath());

    @TempDir
    Path dir;

    private Path clip(String json) throws IOException {
        Path f = dir.resolve("c.json");
        Files.writeString(f, json);
        return f;
    }

    private String refused(String json) throws IOException {
        Path f = clip(json);
        InputException e = assertThrows(InputException.class, () -> ClipIO.resolve(f, ClipIO.read(f, POSES), RIG, false));
        String m = e.getMessage();
        assertTrue(m.startsWith(f + ": "), "names the clip file: " + m);
        assertFalse(m.contains("\n"), "one line: " + m);
        assertTrue(m.length() < 300, "short: " + m.length() + " characters");
        return m;
    }

    @Test
    void aClipNameThatIsNotTextIsRefused() throws IOException {
        assertTrue(refused("{\"name\": {\"a\": 1}, \"keys\": [{\"time\": 0, \"pose\": \"walk\"}]}").contains("\"name\" must be a text"));
        assertTrue(refused("{\"name\": 5, \"keys\": [{\"time\": 0, \"pose\": \"walk\"}]}").contains("\"name\""));
    }

    @Test
    void aPoseNameWithControlCharactersIsRefusedNamingTheKey() throws IOException {
        String m = refused("{\"keys\": [{\"time\": 0, \"pose\": \"walk\"}, {\"time\": 1, \"pose\": \"a\\u0000b\"}]}");
        assertTrue(m.contains("keys[1]") && m.contains("control characters"), m);
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"x/a\\u0000b.json\"}]}").contains("keys[0]"));
    }

    @Test
    void aVeryLongPoseNameIsQuotedShortly() throws IOException {
        String m = refused("{\"keys\": [{\"time\": 0, \"pose\": \"" + "a".repeat(5000) + "\"}]}");
        assertTrue(m.contains("keys[0]") && m.contains("5000 characters"), m);
    }

    @Test
    void aKeyPoseThatIsADeviceOrFolderIsSaidToBeOne() throws IOException {
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"/dev/null\"}]}").contains("the null device"));
        Files.createDirectory(dir.resolve("sub"));
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"sub/\"}]}").contains("a folder"));
    }

    @Test
    void aFrameRateTooSlowForAnyExportIsRefused() throws IOException {
        String m = refused("{\"fps\": 1e-300, \"keys\": [{\"time\": 0, \"pose\": \"walk\"}]}");
        assertTrue(m.contains("at least " + Clip.MIN_FPS), m);
        refused("{\"fps\": -0.0, \"keys\": [{\"time\": 0, \"pose\": \"walk\"}]}");
        refused("{\"fps\": 1e999, \"keys\": [{\"time\": 0, \"pose\": \"walk\"}]}");
    }

    @Test
    void anEnormousKeyCountIsRefusedBeforeTheKeysAreRead() throws IOException {
        StringBuilder b = new StringBuilder("{\"keys\": [");
        for (int i = 0; i <= Clip.MAX_KEYS; i++) {
            b.append(i == 0 ? "" : ",").append("{\"time\": ").append(i * 0.01).append(", \"angles\": {\"head\": 1}}");
        }
        String m = refused(b.append("]}").toString());
        assertTrue(m.contains((Clip.MAX_KEYS + 1) + " keys"), m);
    }

    @Test
    void timesNotIncreasingNameTheKey() throws IOException {
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"walk\"}, {\"time\": 1, \"pose\": \"wave\"}, "
                + "{\"time\": 0.5, \"pose\": \"walk\"}]}").contains("keys[2]"));
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"walk\"}, {\"time\": 601, \"pose\": \"wave\"}]}").contains("keys[1]"));
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"walk\"}, {\"time\": 1e400, \"pose\": \"wave\"}]}").contains("keys[1]"));
        assertTrue(refused("{\"keys\": [{\"time\": 0, \"pose\": \"walk\"}, {\"time\": 4.9e-324, \"pose\": \"wave\"}]}")
                .contains("keys[1]: times must increase strictly (by at least"), "keys closer than a microsecond");
    }

    @Test
    void extremeButValidClipsSampleToFiniteAngles() throws IOException {
        String[] clips = {
            // Bezier eases at the corners of their range, overshooting to +-10
            "{\"fps\": 240, \"keys\": [{\"time\": 0, \"pose\": \"walk\", \"ease\": [0, 0, 0, 0]}, {\"time\": 1, \"pose\": \"wave\", "
                + "\"ease\": [1, 1, 1, 1]}, {\"time\": 2, \"pose\": \"walk\", \"ease\": [0, 10, 1, -10]}, {\"time\": 3, \"pose\": \"sit\"}]}",
            // IK targets on the joint, on the pivot and a million pixels away; chains of 1 and 5
            "{\"loop\": true, \"keys\": [{\"time\": 0, \"targets\": {\"lower_arm_r\": [468, 250]}}, {\"time\": 0.5, \"targets\": "
                + "{\"lower_arm_r\": [382, 222]}}, {\"time\": 1, \"targets\": {\"lower_arm_r\": [1000000, 1000000], "
                + "\"hand_l\": {\"at\": [-1000000, 0], \"chain\": 5}, \"spine\": {\"at\": [320, 400], \"chain\": 1}}}]}",
            // one key; steps far below a frame
            "{\"keys\": [{\"time\": -0.0, \"pose\": \"walk\", \"mirror\": true}]}",
            "{\"fps\": 1, \"keys\": [{\"time\": 0, \"pose\": \"walk\"}, {\"time\": 1e-6, \"pose\": \"wave\"}, {\"time\": 2e-6, \"pose\": \"sit\"}]}",
        };
        for (String json : clips) {
            Path f = clip(json);
            Clip c = ClipIO.read(f, POSES);
            ResolvedClip r = ClipIO.resolve(f, c, RIG, false);
            for (int i = 0; i < c.frameCount(); i++) {
                for (double a : r.sample(c.frameTime(i))) {
                    assertTrue(Double.isFinite(a), json + " frame " + i);
                }
            }
            for (double t : new double[]{-1e308, -0.0, Double.MIN_VALUE, 1e308, Double.NaN}) {
                for (double a : r.sample(t)) {
                    assertTrue(Double.isFinite(a), json + " at " + t);
                }
            }
        }
    }

    @Test
    void aClipArgumentThatIsNotAFileIsSaidPlainly() throws IOException {
        assertTrue(assertThrows(InputException.class, () -> ClipIO.locate("", List.of(dir))).getMessage().contains("empty"));
        assertTrue(assertThrows(InputException.class, () -> ClipIO.locate("a\0b", List.of(dir))).getMessage()
                .contains("not a usable file name"));
        assertTrue(assertThrows(InputException.class, () -> ClipIO.locate("/dev/null", List.of(dir))).getMessage()
                .contains("the null device"));
        assertTrue(assertThrows(InputException.class, () -> ClipIO.locate(dir.toString(), List.of(dir))).getMessage()
                .contains("folder"));
        Path fifo = dir.resolve("fifo.json");
        assumeFifo(fifo);
        assertTrue(assertThrows(InputException.class, () -> ClipIO.locate(fifo.toString(), List.of(dir))).getMessage()
                .contains("pipe"));
        assertTrue(assertThrows(InputException.class, () -> ClipIO.locate("fifo", List.of(dir))).getMessage()
                .contains("pipe"), "a stored clip that is a pipe");
        assertEquals(fifo, assertThrows(InputException.class, () -> ClipIO.locate("fifo", List.of(dir))).file());
    }

    private static void assumeFifo(Path p) {
        try {
            int rc = new ProcessBuilder("mkfifo", p.toString()).start().waitFor();
            org.junit.jupiter.api.Assumptions.assumeTrue(rc == 0, "mkfifo failed");
        } catch (IOException | InterruptedException e) {
            org.junit.jupiter.api.Assumptions.abort("no mkfifo: " + e);
        }
    }
}
