package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.TestRigs;

class RigIOTest {
    @TempDir
    Path dir;

    private InputException bad(String json) throws IOException {
        Path f = dir.resolve("bad.rig.json");
        Files.writeString(f, json);
        InputException e = assertThrows(InputException.class, () -> RigIO.read(f));
        assertTrue(e.getMessage().startsWith(f.toString()), "names the file: " + e.getMessage());
        return e;
    }

    @Test
    void roundTripKeepsEveryBone() {
        SkeletonData rig = TestRigs.biped();
        Path f = dir.resolve("biped.json");
        RigIO.write(f, rig);
        SkeletonData back = RigIO.read(f);
        assertEquals(rig.name(), back.name());
        assertEquals(rig.boneCount(), back.boneCount());
        for (int i = 0; i < rig.boneCount(); i++) {
            assertEquals(rig.bone(i), back.bone(i));
        }
    }

    @Test
    void readsTheDocumentedFormatWithOptionalFields() throws IOException {
        Path f = dir.resolve("r.json");
        Files.writeString(f, """
                {"name": "arm", "bones": [
                  {"name": "upper", "parent": null, "start": [10, 20], "end": [50, 20.5], "reach": 1.5},
                  {"name": "lower", "parent": "upper", "start": [50, 20.5], "end": [90, 21], "order": 7}
                ]}""");
        SkeletonData s = RigIO.read(f);
        BoneData upper = s.bone(0), lower = s.bone(1);
        assertEquals(1.5, upper.reach());
        assertEquals(0, upper.order());
        assertEquals(7, lower.order());
        assertEquals(20.5, lower.startY());
        assertEquals(0, lower.parent());
    }

    @Test
    void malformedJsonNamesLineAndColumn() throws IOException {
        InputException e = bad("{\"name\": \"x\",\n  \"bones\": [ {\"name\": \"a\" \"parent\": null} ]}");
        assertTrue(e.getMessage().contains("malformed JSON at line 2"), e.getMessage());
        assertTrue(e.getMessage().contains("column"), e.getMessage());
    }

    @Test
    void unknownParentNamesTheBone() throws IOException {
        InputException e = bad("{\"bones\": [{\"name\": \"a\", \"parent\": null, \"start\": [0,0], \"end\": [1,0]},"
                + "{\"name\": \"b\", \"parent\": \"ghost\", \"start\": [1,0], \"end\": [2,0]}]}");
        assertTrue(e.getMessage().contains("bone 'b'") && e.getMessage().contains("ghost"), e.getMessage());
    }

    @Test
    void badFieldsAreNamed() throws IOException {
        assertTrue(bad("{\"bones\": [{\"name\": \"a\", \"parent\": null, \"start\": [0], \"end\": [1,0]}]}")
                .getMessage().contains("bone 'a': \"start\""));
        assertTrue(bad("{\"bones\": [{\"name\": \"a\", \"parent\": null, \"start\": [0,0]}]}")
                .getMessage().contains("missing field \"end\""));
        assertTrue(bad("{\"bones\": [{\"name\": \"a\", \"parent\": null, \"start\": [0,0], \"end\": [0,0]}]}")
                .getMessage().contains("zero length"));
        assertTrue(bad("{\"bones\": [{\"name\": \"a\", \"start\": [0,0], \"end\": [1,0], \"lenght\": 3}]}")
                .getMessage().contains("unknown field \"lenght\""));
        assertTrue(bad("[1, 2]").getMessage().contains("JSON object"));
        assertTrue(bad("").getMessage().contains("empty"));
    }

    @Test
    void missingFileIsNamed() {
        Path f = dir.resolve("nope.json");
        InputException e = assertThrows(InputException.class, () -> RigIO.read(f));
        assertEquals(f + ": no such file", e.getMessage());
    }
}
