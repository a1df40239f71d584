package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.RigIO;
import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/** Extreme option values and rigs get a short, true message instead of work without end or a wrong hint. */
class CommandBoundsTest {
    @TempDir
    Path dir;
    CliFixture cli;

    @BeforeEach
    void setUp() {
        cli = new CliFixture(dir);
    }

    @Test
    void aTinyCellSaysSoBriefly() {
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--cell", "1e-300",
                "--out", dir.resolve("w.csv").toString());
        assertEquals(2, cli.exit);
        String first = cli.err.lines().findFirst().orElse("");
        assertTrue(first.contains("--cell must be a number of pixels from 0.25 to 1024") && first.length() < 200, first);
    }

    @Test
    void benchRunCountsAreBounded() {
        cli.run("bench", "--runs", "2147483647");
        assertEquals(2, cli.exit);
        assertTrue(cli.err.contains("--runs must be 1 to 10000"), cli.err);
        cli.run("bench", "--warmup", "2000000000");
        assertEquals(2, cli.exit);
        assertFalse(cli.err.contains("--cell"), cli.err);
        cli.run("bench", "fit", "--runs", "100000000");
        assertEquals(2, cli.exit, "bench fit too: " + cli.err);
        assertTrue(cli.err.contains("--runs must be 1 to 10000"), cli.err);
    }

    @Test
    void aRigWithTooManyBonesIsRefusedForEveryMethod() {
        List<BoneSpec> bones = new ArrayList<>();
        bones.add(new BoneSpec("b0", null, 10, 10, 11, 10));
        for (int i = 1; i < 1200; i++) {
            bones.add(new BoneSpec("b" + i, "b" + (i - 1), 10 + i * 0.3, 10, 10 + (i + 1) * 0.3, 10));
        }
        Path big = dir.resolve("big.rig.json");
        RigIO.write(big, SkeletonData.of("chain", bones));
        for (String method : new String[]{"binary", "gaussian", "contour"}) {
            cli.run("weights", "--image", cli.picture.toString(), "--rig", big.toString(), "--skinning", method,
                    "--out", dir.resolve("w.csv").toString());
            assertEquals(1, cli.exit, cli.err);
            assertTrue(cli.err.contains("1200 bones; skinning binds at most 1000"), cli.err);
            assertTrue(cli.err.contains("big.rig.json: has 1200 bones"), "names the rig, not the picture: " + cli.err);
            assertFalse(cli.err.contains("--cell"), cli.err);
        }
        assertFalse(Files.exists(dir.resolve("w.csv")));
    }

    @Test
    void formulaLikeBoneNamesAreQuotedInTheCsv() {
        assertEquals("\"'=HYPERLINK(\"\"x\"\")\"", WeightsCommand.csvField("=HYPERLINK(\"x\")"));
        assertEquals("\"'+1\"", WeightsCommand.csvField("+1"));
        assertEquals("\"'-2\"", WeightsCommand.csvField("-2"));
        assertEquals("\"'@SUM(A1)\"", WeightsCommand.csvField("@SUM(A1)"));
        assertEquals("spine", WeightsCommand.csvField("spine"));
        assertEquals("\"a,b\"", WeightsCommand.csvField("a,b"));
    }
}
