package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Outputs are checked before any work: never an input, the right extension, a replaceable file. */
class OutputTargetTest {
    @TempDir
    Path dir;

    @Test
    void aMissingInputNamedAsTheOutputIsReportedMissingNotAsACollision() {
        Path in = dir.resolve("gone.png");
        InputException e = assertThrows(InputException.class, () -> OutputTarget.file(in, ".png", in));
        assertTrue(e.getMessage().endsWith("gone.png: no such file"), e.getMessage());
        assertFalse(Files.exists(in), "nothing was written");
    }

    @Test
    void anOutputIsNeverAnInput() throws Exception {
        Path in = Files.writeString(dir.resolve("x.png"), "picture");
        InputException e = assertThrows(InputException.class, () -> OutputTarget.file(in, ".png", in));
        assertTrue(e.getMessage().contains("is also an input"), e.getMessage());
        Path alias = dir.resolve("sub/../x.png");
        Files.createDirectories(dir.resolve("sub"));
        assertThrows(InputException.class, () -> OutputTarget.file(alias, ".png", in));
        Path link = Files.createSymbolicLink(dir.resolve("l.png"), in);
        assertThrows(InputException.class, () -> OutputTarget.file(link, ".png", in));
        Path hard = Files.createLink(dir.resolve("h.png"), in);
        assertThrows(InputException.class, () -> OutputTarget.file(hard, ".png", in));
        assertThrows(InputException.class, () -> OutputTarget.folder(in, in));
        assertEquals("picture", Files.readString(in));
    }

    @Test
    void theExtensionMustMatchWhatIsWritten() {
        InputException e = assertThrows(InputException.class, () -> OutputTarget.file(dir.resolve("a.rig.json"), ".png"));
        assertEquals(dir.resolve("a.rig.json") + ": the output name must end in .png (a PNG picture is written)", e.getMessage());
        assertThrows(InputException.class, () -> OutputTarget.file(dir.resolve("w.csv.png"), ".csv"));
        assertEquals(dir.resolve("UP.PNG"), OutputTarget.file(dir.resolve("UP.PNG"), ".png"));
    }

    @Test
    void aWriteProtectedFileIsNotReplaced() throws Exception {
        Path ro = Files.writeString(dir.resolve("ro.png"), "keep");
        Files.setPosixFilePermissions(ro, PosixFilePermissions.fromString("r--r--r--"));
        InputException e = assertThrows(InputException.class, () -> OutputTarget.file(ro, ".png"));
        assertTrue(e.getMessage().contains("write-protected"), e.getMessage());
        assertThrows(InputException.class, () -> AtomicFiles.write(ro, new byte[]{1, 2}));
        assertEquals("keep", Files.readString(ro));
    }

    @Test
    void aParentThatIsAFileIsNotAMissingFolder() throws Exception {
        Path f = Files.writeString(dir.resolve("f"), "x");
        InputException e = assertThrows(InputException.class, () -> OutputTarget.file(f.resolve("o.png"), ".png"));
        assertTrue(e.getMessage().endsWith(f + " is a file, not a folder"), e.getMessage());
        e = assertThrows(InputException.class, () -> OutputTarget.folder(f.resolve("frames")));
        assertTrue(e.getMessage().contains(f + " is a file, not a folder"), e.getMessage());
    }

    @Test
    void aFolderThatCannotBeCreatedSaysWhy() {
        InputException e = assertThrows(InputException.class, () -> OutputTarget.folder(Path.of("/proc/posegen-frames")));
        assertTrue(e.getMessage().matches(".*cannot create the folder \\(.+\\)"), e.getMessage());
        assertFalse(e.getMessage().contains("/proc/posegen-frames (/proc"), e.getMessage());
    }

    @Test
    void pipesAndDevicesAreNotReplaced() {
        InputException e = assertThrows(InputException.class, () -> AtomicFiles.write(Path.of("/dev/null"), new byte[1]));
        assertTrue(e.getMessage().contains("not a regular file"), e.getMessage());
    }

    @Test
    void longNamesGetShortTemporaryFiles() throws Exception {
        Path out = dir.resolve("n".repeat(251) + ".png"); // 255 bytes: the longest name the file system takes
        AtomicFiles.write(out, new byte[]{7});
        assertArrayEquals(new byte[]{7}, Files.readAllBytes(out));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(1, s.count(), "only the output is left");
        }
        InputException e = assertThrows(InputException.class, () -> OutputTarget.file(dir.resolve("n".repeat(256) + ".png"), ".png"));
        assertTrue(e.getMessage().contains("bytes long; at most 255"), e.getMessage());
    }
}
