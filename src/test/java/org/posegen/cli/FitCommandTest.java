package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.AtomicFiles;
import org.posegen.io.RigIO;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.SyntheticFigure;

class FitCommandTest {
    @TempDir
    Path dir;

    /** A T-posed figure on the right of a wide picture, where the default character's rig would be far off. */
    private Path figure(SyntheticFigure f) {
        Path p = dir.resolve("figure.png");
        AtomicFiles.writePng(p, f.draw());
        return p;
    }

    private static SyntheticFigure wide() {
        SyntheticFigure f = new SyntheticFigure("wide", 1100, 500, 420);
        f.centreX = 800;
        return f;
    }

    @Test
    void fitWritesAValidRigAndReportsEveryJointsConfidence() {
        SyntheticFigure f = wide();
        Path pic = figure(f), out = dir.resolve("fitted.rig.json");
        CliFixture cli = new CliFixture(dir).run("fit", "--image", pic.toString(), "--out", out.toString(), "--report");
        assertEquals(0, cli.exit, cli.err);
        SkeletonData rig = RigIO.read(out);
        double[] j = Biped.joints(rig);
        for (int i = 0; i < Biped.JOINT_COUNT; i++) {
            assertEquals(f.joints[2 * i], j[2 * i], 0.08 * 420, Biped.JOINTS.get(i));
            assertEquals(f.joints[2 * i + 1], j[2 * i + 1], 0.08 * 420, Biped.JOINTS.get(i));
        }
        for (String name : Biped.JOINTS) {
            assertTrue(cli.out.lines().anyMatch(l -> l.startsWith(name + " ") && l.contains("confidence")), name + " in\n" + cli.out);
        }
        assertTrue(cli.out.contains("unsure:"), cli.out);
        assertTrue(cli.out.contains("wrote " + out), cli.out);
    }

    @Test
    void aPictureThatIsNoBipedExitsOneWithOneLineAndWritesNothing() throws IOException {
        Path pic = dir.resolve("empty.png"), out = dir.resolve("r.json");
        AtomicFiles.writePng(pic, new BufferedImage(50, 40, BufferedImage.TYPE_INT_ARGB));
        CliFixture cli = new CliFixture(dir).run("fit", "--image", pic.toString(), "--out", out.toString());
        assertEquals(1, cli.exit);
        assertEquals(1, cli.err.strip().lines().count(), cli.err);
        assertTrue(cli.err.contains(pic.toString()) && cli.err.contains("no opaque pixels"), cli.err);
        assertFalse(cli.err.contains("Exception"), cli.err);
        assertFalse(Files.exists(out));
        cli.run("render", "--image", pic.toString(), "--out", dir.resolve("x.png").toString());
        assertEquals(1, cli.exit);
        assertTrue(cli.err.contains("cannot fit the biped") && !cli.err.contains("--rig"), "nothing to place bones on: " + cli.err);
        // a silhouette that is no biped (a disc): the way on is to place the bones by hand
        BufferedImage disc = new BufferedImage(120, 120, BufferedImage.TYPE_INT_ARGB);
        java.awt.Graphics2D g = disc.createGraphics();
        g.setColor(java.awt.Color.RED);
        g.fillOval(10, 10, 100, 100);
        g.dispose();
        Path round = dir.resolve("disc.png");
        AtomicFiles.writePng(round, disc);
        cli.run("fit", "--image", round.toString(), "--out", out.toString());
        assertEquals(1, cli.exit);
        assertTrue(cli.err.contains("no recognisable biped") && cli.err.contains("drag the skeleton's points onto the character,"
                + " File > Save Rig, then pass --rig"), cli.err);
    }

    @Test
    void weightsWithAnImageAndNoRigUseTheFittedRig() throws IOException {
        SyntheticFigure f = wide();
        Path pic = figure(f), csv = dir.resolve("w.csv");
        CliFixture cli = new CliFixture(dir).run("weights", "--image", pic.toString(), "--skinning", "binary", "--out", csv.toString());
        assertEquals(0, cli.exit, cli.err);
        List<String> lines = Files.readAllLines(csv);
        List<String> header = List.of(lines.get(0).split(","));
        // the vertex nearest the left hand's tip belongs to the left hand or forearm
        double hx = f.joints[2 * 7], hy = f.joints[2 * 7 + 1];
        String[] best = null;
        double bd = Double.MAX_VALUE;
        for (String line : lines.subList(1, lines.size())) {
            String[] v = line.split(",");
            double d = Math.hypot(Double.parseDouble(v[1]) - hx, Double.parseDouble(v[2]) - hy);
            if (d < bd) {
                bd = d;
                best = v;
            }
        }
        int hand = header.indexOf("hand_l"), fore = header.indexOf("lower_arm_l");
        assertTrue(Double.parseDouble(best[hand]) == 1 || Double.parseDouble(best[fore]) == 1, String.join(",", best));
    }

    /** The automatic fit behind --image says which joints it is unsure of (the user cannot see them on the command line). */
    @Test
    void theAutomaticFitNamesTheJointsItIsUnsureOf() throws IOException {
        Path pic = Files.copy(Path.of("src/test/resources/fit/police.png"), dir.resolve("police.png")), csv = dir.resolve("w.csv");
        org.posegen.skeleton.fit.FitResult fit = org.posegen.skeleton.fit.BipedFit.fit(org.posegen.io.PictureIO.read(pic));
        CliFixture cli = new CliFixture(dir).run("weights", "--image", pic.toString(), "--skinning", "binary", "--out", csv.toString());
        assertEquals(0, cli.exit, cli.err);
        int unsure = 0;
        for (int j = 0; j < Biped.JOINT_COUNT; j++) {
            if (fit.confidence(j) < org.posegen.skeleton.fit.FitResult.UNSURE) {
                unsure++;
                assertTrue(cli.err.contains(Biped.JOINT_LABELS.get(j)), Biped.JOINT_LABELS.get(j) + ": " + cli.err);
            }
        }
        assertTrue(unsure > 0, "the police officer's fit is unsure of some joints");
        assertTrue(cli.err.startsWith("posegen: note: the skeleton fitted to police.png may be off at the "), cli.err);
        CliFixture rigged = new CliFixture(dir);
        rigged.run("weights", "--image", rigged.picture.toString(), "--rig", rigged.rig.toString(), "--out", csv.toString());
        assertEquals(0, rigged.exit, rigged.err);
        assertFalse(rigged.err.contains("may be off"), "a rig given with --rig is not fitted, so nothing is said: " + rigged.err);
    }

    @Test
    void benchFitTimesTheDefaultCharacterAndA2048Picture() {
        CliFixture cli = new CliFixture(dir).run("bench", "fit", "--runs", "1", "--warmup", "0");
        assertEquals(0, cli.exit, cli.err);
        assertTrue(cli.out.contains("bench fit picture=640x720 median_ms="), cli.out);
        assertTrue(cli.out.contains("bench fit picture=2048x2048 median_ms="), cli.out);
        assertTrue(cli.out.contains("cpu_median_ms="), cli.out);
    }
}
