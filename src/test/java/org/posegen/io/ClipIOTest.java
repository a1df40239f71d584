package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.animation.Clip;
import org.posegen.animation.Ease;
import org.posegen.animation.ResolvedClip;
import org.posegen.skeleton.SkeletonData;

class ClipIOTest {
    static final SkeletonData RIG = RigIO.read(Path.of("assets/character.rig.json"));
    static final List<Path> POSES = List.of(Path.of("poses").toAbsolutePath());

    @TempDir
    Path dir;

    private Path clip(String json) throws IOException {
        Path f = dir.resolve("c.json");
        Files.writeString(f, json);
        return f;
    }

    private String error(String json) throws IOException {
        Path f = clip(json);
        InputException e = assertThrows(InputException.class, () -> {
            Clip c = ClipIO.read(f, POSES);
            ClipIO.resolve(f, c, RIG, false);
        });
        assertTrue(e.getMessage().startsWith(f + ": "), "names the file: " + e.getMessage());
        assertEquals(f, e.file());
        return e.getMessage();
    }

    @Test
    void readsTheIssuesExample() throws IOException {
        Path f = clip("""
                {"name": "walk", "fps": 24, "loop": true,
                 "keys": [
                   {"time": 0.0,  "pose": "walk",                        "ease": "smooth"},
                   {"time": 0.5,  "angles": {"upper_leg_l": 250, "upper_leg_r": 290}, "ease": [0.42, 0, 0.58, 1]},
                   {"time": 1.0,  "pose": "walk", "mirror": true}]}""");
        Clip c = ClipIO.read(f, POSES);
        assertEquals("walk", c.name());
        assertEquals(24, c.frameCount());
        assertEquals(Ease.SMOOTH, c.keys().get(0).ease());
        assertEquals(Ease.bezier(0.42, 0, 0.58, 1), c.keys().get(1).ease());
        assertEquals(Ease.LINEAR, c.keys().get(2).ease());
        assertTrue(c.keys().get(2).mirror());
        assertEquals(13, c.keys().get(0).pose().anglesDegrees().size(), "the walk pose's angles");
        ResolvedClip r = ClipIO.resolve(f, c, RIG, false);
        assertEquals(3, r.keyCount());
        // round trip: written and read back, the same clip
        Path back = dir.resolve("back.json");
        ClipIO.write(back, c);
        Clip again = ClipIO.read(back, POSES);
        assertEquals(c, again);
    }

    @Test
    void inlineAnglesOverrideTheNamedPose() throws IOException {
        Path f = clip("{\"fps\": 10, \"keys\": [{\"time\": 0, \"pose\": \"wave\", \"angles\": {\"upper_arm_r\": 10}}]}");
        Clip c = ClipIO.read(f, POSES);
        assertEquals("c", c.name(), "named after the file");
        assertEquals(10.0, c.keys().get(0).pose().anglesDegrees().get("upper_arm_r"));
        assertEquals(95.0, c.keys().get(0).pose().anglesDegrees().get("lower_arm_r"));
        double[] a = ClipIO.resolve(f, c, RIG, false).sample(0);
        assertEquals(Math.toRadians(10), a[RIG.indexOf("upper_arm_r")], 1e-9);
    }

    @Test
    void badClipsAreRefusedNamingFileKeyAndProblem() throws IOException {
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"angles\": {\"tail\": 3}}]}")
                .contains("keys[0]: the key names bone 'tail'"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}, {\"time\": 1, \"pose\": \"fly\"}]}")
                .contains("keys[1]: unknown pose 'fly'"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}, {\"time\": 1, \"pose\": \"walk\"},"
                + " {\"time\": 0.5, \"pose\": \"wave\"}]}").contains("keys[2]: times must increase strictly"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}, {\"time\": 1e-300, \"pose\": \"walk\"}]}")
                .contains("keys[1]: times must increase strictly (by at least 1.0E-6 s)"), "keys closer than a microsecond");
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0.2, \"pose\": \"wave\"}]}")
                .contains("keys[0]: the first key's time must be 0"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\", \"ease\": \"bouncy\"}]}")
                .contains("keys[0]: bad \"ease\": unknown ease 'bouncy'"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\", \"ease\": [1.5, 0, 0.5, 1]}]}")
                .contains("keys[0]: bad \"ease\": Bezier x1 and x2 must lie in [0, 1]"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\", \"ease\": [0.5, 1]}]}")
                .contains("keys[0]: bad \"ease\""));
        assertTrue(error("{\"fps\": 0, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}]}").contains("fps must be more than 0"));
        assertTrue(error("{\"fps\": 241, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}]}").contains("at most 240"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}, {\"time\": 600.5, \"pose\": \"wave\"}]}")
                .contains("keys[1]: time 600.5 s makes the clip longer than 10 minutes"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0}]}").contains("keys[0]: a key needs"));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"pose\": \"wave\", \"speed\": 2}]}")
                .contains("keys[0]: unknown field \"speed\""));
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0,\n \"pose\": \"wave\"}").contains("line 2"),
                "malformed JSON names line and column");
        assertTrue(error("{\"fps\": 24, \"keys\": [{\"time\": 0, \"targets\": {\"hand_r\": {\"at\": [1, 2], \"chain\": 9}}}]}")
                .contains("keys[0]: target of 'hand_r': chain must be 1 to 8"));
        assertTrue(error("{\"fps\": 24, \"loop\": true, \"keys\": [{\"time\": 0, \"pose\": \"wave\"}]}")
                .contains("a looping clip needs at least two keys"));
    }

    @Test
    void storedClipNamesAreLookedUpInOrder() throws IOException {
        Path a = Files.createDirectories(dir.resolve("a"));
        Path b = Files.createDirectories(dir.resolve("b"));
        Files.writeString(b.resolve("hop.json"), "{\"fps\": 12, \"keys\": [{\"time\": 0, \"angles\": {}}]}");
        assertEquals(b.resolve("hop.json"), ClipIO.locate("hop", List.of(a, b)));
        InputException e = assertThrows(InputException.class, () -> ClipIO.locate("skip", List.of(a, b)));
        assertTrue(e.getMessage().startsWith("skip: no such clip file"), e.getMessage());
        Clip hop = ClipIO.read(b.resolve("hop.json"), POSES);
        assertArrayEquals(new org.posegen.skeleton.Skeleton(RIG).angles(), ClipIO.resolve(b, hop, RIG, false).sample(0), 1e-9,
                "an empty angles key is the rest pose");
    }
}
