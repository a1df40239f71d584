package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.testutil.TestRigs;

class WeightsCommandTest {
    @TempDir
    Path dir;

    @Test
    void writesOneRowPerVertexWithRigOrderHeaderAndNormalisedWeights() throws IOException {
        CliFixture cli = new CliFixture(dir);
        Path csv = dir.resolve("w.csv");
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--cell", "10", "--out", csv.toString());
        assertEquals(0, cli.exit, cli.err);
        List<String> lines = Files.readAllLines(csv);
        var rig = TestRigs.biped();
        StringBuilder header = new StringBuilder("vertex,x,y");
        rig.bones().forEach(b -> header.append(',').append(b.name()));
        assertEquals(header.toString(), lines.get(0));
        assertTrue(lines.size() > 100);
        for (int i = 1; i < lines.size(); i++) {
            String[] f = lines.get(i).split(",");
            assertEquals(3 + rig.boneCount(), f.length);
            assertEquals(i - 1, Integer.parseInt(f[0]));
            double x = Double.parseDouble(f[1]), y = Double.parseDouble(f[2]);
            assertTrue(x >= 0 && x <= 400 && y >= 0 && y <= 500);
            double sum = 0;
            for (int b = 3; b < f.length; b++) {
                sum += Double.parseDouble(f[b]);
            }
            assertEquals(1.0, sum, 1e-5, "row " + i);
        }
    }

    @Test
    void binaryRowsAreOneHot() throws IOException {
        CliFixture cli = new CliFixture(dir);
        Path csv = dir.resolve("b.csv");
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--skinning", "binary", "--out", csv.toString());
        assertEquals(0, cli.exit, cli.err);
        for (String line : Files.readAllLines(csv).subList(1, 50)) {
            String[] f = line.split(",");
            int ones = 0;
            for (int b = 3; b < f.length; b++) {
                double w = Double.parseDouble(f[b]);
                assertTrue(w == 0 || w == 1);
                ones += w == 1 ? 1 : 0;
            }
            assertEquals(1, ones);
        }
    }

    @Test
    void boneNamesWithCommasAndQuotesAreQuotedInTheHeader() {
        assertEquals("plain", WeightsCommand.csvField("plain"));
        assertEquals("\"a,b\"", WeightsCommand.csvField("a,b"));
        assertEquals("\"sp\"\"ine\"", WeightsCommand.csvField("sp\"ine"));
    }
}
