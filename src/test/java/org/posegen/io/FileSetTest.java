package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files written as one set (an engine export's three files): after a failure or a cancel the folder
 * holds all the old files, after success all the new ones, and a commit cut short by a kill is
 * finished by the next run writing there; no temporary file is left.
 */
class FileSetTest {
    @TempDir
    Path dir;
    Path a;
    Path b;
    Path c;

    @BeforeEach
    void oldFiles() throws IOException {
        a = dir.resolve("x.png");
        b = dir.resolve("x.bin");
        c = dir.resolve("x.gltf");
        for (Path p : List.of(a, b, c)) {
            Files.writeString(p, "old " + p.getFileName());
        }
    }

    private void assertAll(String version) throws IOException {
        for (Path p : List.of(a, b, c)) {
            assertEquals(version + " " + p.getFileName(), Files.readString(p), p.getFileName() + " is the " + version + " one");
        }
        assertEquals(List.of(), temporaries(), "no temporary file is left");
    }

    private List<Path> temporaries() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".posegen-")).toList();
        }
    }

    private static byte[] text(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }

    @Test
    void successReplacesAllThree() throws IOException {
        try (FileSet set = FileSet.begin(null)) {
            for (Path p : List.of(a, b, c)) {
                set.write(p, text("new " + p.getFileName()));
            }
            assertEquals("old x.png", Files.readString(a), "nothing is replaced before the commit");
            set.commit();
        }
        assertAll("new");
    }

    @Test
    void aFailureOnTheLastFileLeavesAllTheOldOnes() throws IOException {
        InputException e = assertThrows(InputException.class, () -> {
            try (FileSet set = FileSet.begin(null)) {
                set.write(a, text("new x.png"));
                set.write(b, text("new x.bin"));
                set.write(c, out -> {
                    out.write(text("new x.g"));
                    throw new IOException("No space left on device");
                });
                set.commit();
            }
        });
        assertTrue(e.getMessage().startsWith(c.toString()) && e.getMessage().contains("the disk is full"), e.getMessage());
        assertAll("old");
    }

    @Test
    void aWriteProtectedMemberIsRefusedAndTheOthersStay() throws IOException {
        Files.setPosixFilePermissions(c, PosixFilePermissions.fromString("r--r--r--"));
        InputException e = assertThrows(InputException.class, () -> {
            try (FileSet set = FileSet.begin(null)) {
                set.write(a, text("new x.png"));
                set.write(b, text("new x.bin"));
                set.write(c, text("new x.gltf"));
                set.commit();
            }
        });
        assertTrue(e.getMessage().contains("write-protected"), e.getMessage());
        assertAll("old");
    }

    @Test
    void aCancelBetweenFilesLeavesAllTheOldOnes() throws IOException {
        AtomicBoolean cancel = new AtomicBoolean();
        assertThrows(CancellationException.class, () -> {
            try (FileSet set = FileSet.begin(cancel::get)) {
                set.write(a, text("new x.png"));
                set.write(b, text("new x.bin"));
                cancel.set(true); // pressed while the last file is prepared
                set.write(c, text("new x.gltf"));
                set.commit();
            }
        });
        assertAll("old");
        assertThrows(CancellationException.class, () -> {
            try (FileSet set = FileSet.begin(cancel::get)) {
                set.commit();
            }
        }, "also right before the commit");
    }

    @Test
    void aCommitCutShortIsFinishedByTheNextRun() throws IOException {
        // The state a kill leaves after the commit record was made and one file moved: the record
        // and two temporary files with the new content, one file already new.
        Path ta = AtomicFiles.writeTemporary(a, a, out -> out.write(text("new x.png")));
        Path tb = AtomicFiles.writeTemporary(b, b, out -> out.write(text("new x.bin")));
        Path tc = AtomicFiles.writeTemporary(c, c, out -> out.write(text("new x.gltf")));
        Path record = TempFiles.reserve(dir, "set");
        Files.writeString(record, "{\"format\": \"" + FileSet.HEADER + "\", \"moves\": [[\"" + ta + "\", \"" + a + "\"], [\""
                + tb + "\", \"" + b + "\"], [\"" + tc + "\", \"" + c + "\"]]}");
        AtomicFiles.moveIntoPlace(ta, a);
        for (Path p : List.of(ta, tb, tc, record)) {
            TempFiles.release(p); // the process that made them is gone
        }
        assertEquals("old x.bin", Files.readString(b));
        assertEquals(3, TempFiles.sweep(dir), "the record and the two temporary files left are handled");
        assertAll("new");
    }

    @Test
    void aPlantedRecordMovesNothingButPosegensOwnTemporaryFilesInTheirFolder() throws IOException {
        Path elsewhere = Files.createDirectories(dir.resolve("elsewhere"));
        Path victim = Files.writeString(elsewhere.resolve("secret.txt"), "keep me");
        Path notOurs = Files.writeString(dir.resolve("plain.txt"), "not a temporary file");
        Path record = dir.resolve(".posegen-7fffffff-0001.set"); // a process that does not run
        Files.writeString(record, "{\"format\": \"" + FileSet.HEADER + "\", \"moves\": [[\"" + victim + "\", \"" + a
                + "\"], [\"" + notOurs + "\", \"" + b + "\"]]}");
        TempFiles.sweep(dir);
        assertEquals("keep me", Files.readString(victim), "a file of another folder is not moved");
        assertEquals("not a temporary file", Files.readString(notOurs));
        assertEquals("old x.png", Files.readString(a));
        assertEquals("old x.bin", Files.readString(b));
        assertEquals(List.of(), temporaries(), "the record is removed");
    }

    @Test
    void namesWithLineBreaksAndTabsSurviveTheRecord() throws IOException {
        Path odd = Files.createDirectories(dir.resolve("line\nbreak\tfolder"));
        Path x = odd.resolve("x\n.gltf"), y = odd.resolve("x\t.bin");
        try (FileSet set = FileSet.begin(null)) {
            set.write(y, text("bin"));
            set.write(x, text("gltf"));
            set.commit();
        }
        assertEquals("gltf", Files.readString(x));
        assertEquals("bin", Files.readString(y));
        try (Stream<Path> s = Files.list(odd)) {
            assertEquals(2, s.count(), "nothing else left");
        }
    }

    @Test
    void aSetNeverWritesTheSameFileTwice() {
        assertThrows(IllegalArgumentException.class, () -> {
            try (FileSet set = FileSet.begin(null)) {
                set.write(a, text("1"));
                set.write(dir.resolve("./x.png"), text("2"));
            }
        });
        assertArrayEquals(text("old x.png"), read(a));
    }

    private static byte[] read(Path p) {
        try {
            return Files.readAllBytes(p);
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }
}
