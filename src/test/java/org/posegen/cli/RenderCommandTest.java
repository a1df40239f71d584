package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.PoseIO;
import org.posegen.skeleton.Pose;
import org.posegen.testutil.GlTestSupport;

/** render and animate end to end, through a real offscreen context. */
class RenderCommandTest {
    @TempDir
    Path dir;
    CliFixture cli;

    @BeforeEach
    void setUp() {
        GlTestSupport.assumeGl();
        cli = new CliFixture(dir);
    }

    @Test
    void renderWritesAPngWithAlphaAtTheRequestedScale() throws IOException {
        Path pose = dir.resolve("up.json");
        PoseIO.write(pose, new Pose("up", java.util.Map.of("upper_arm_r", 90.0)));
        Path out = dir.resolve("posed.png");
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--pose", pose.toString(),
                "--scale", "0.5", "--bones", "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        BufferedImage img = ImageIO.read(out.toFile());
        assertEquals(200, img.getWidth());
        assertEquals(250, img.getHeight());
        assertTrue(img.getColorModel().hasAlpha());
        assertEquals(0, img.getRGB(0, 0) >>> 24);
        try (Stream<Path> s = Files.list(dir)) {
            assertTrue(s.noneMatch(p -> p.getFileName().toString().endsWith(".tmp")), "no temporary left");
        }
    }

    @Test
    void animateWritesNumberedFramesFromStartToTarget() throws IOException {
        Path a = dir.resolve("a.json"), b = dir.resolve("b.json");
        PoseIO.write(a, new Pose("a", java.util.Map.of("upper_arm_r", 0.0)));
        PoseIO.write(b, new Pose("b", java.util.Map.of("upper_arm_r", 90.0)));
        Path frames = dir.resolve("frames");
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--from", a.toString(),
                "--to", b.toString(), "--frames", "4", "--prefix", "wave", "--out", frames.toString());
        assertEquals(0, cli.exit, cli.err);
        List<String> names;
        try (Stream<Path> s = Files.list(frames)) {
            names = s.map(p -> p.getFileName().toString()).sorted().toList();
        }
        assertEquals(List.of("wave_0001.png", "wave_0002.png", "wave_0003.png", "wave_0004.png"), names);
        // the first frame equals a render of the start pose, the last of the target pose
        Path first = dir.resolve("first.png"), last = dir.resolve("last.png");
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--pose", a.toString(), "--out", first.toString());
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--pose", b.toString(), "--out", last.toString());
        assertSamePixels(first, frames.resolve("wave_0001.png"));
        assertSamePixels(last, frames.resolve("wave_0004.png"));
        assertFalse(samePixels(frames.resolve("wave_0002.png"), frames.resolve("wave_0003.png")), "in-betweens differ");
    }

    @Test
    void unwritableOutputFolderIsReportedAndNothingIsWritten() throws IOException {
        Path ro = Files.createDirectories(dir.resolve("ro"));
        Path out = ro.resolve("x.png");
        assertTrue(ro.toFile().setWritable(false, false));
        try {
            cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", out.toString());
            if (Files.isWritable(ro)) {
                return; // running as root: permissions are not enforced; the missing-folder case below still is
            }
            assertEquals(1, cli.exit);
            assertTrue(cli.err.contains(out.toString()), cli.err);
            assertFalse(Files.exists(out));
        } finally {
            ro.toFile().setWritable(true, false);
        }
        Path missing = dir.resolve("absent/x.png");
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", missing.toString());
        assertEquals(1, cli.exit);
        assertTrue(cli.err.contains(missing.toString()) && cli.err.contains("does not exist"), cli.err);
        assertFalse(Files.exists(missing));
    }

    private static void assertSamePixels(Path a, Path b) throws IOException {
        assertTrue(samePixels(a, b), a + " vs " + b);
    }

    private static boolean samePixels(Path a, Path b) throws IOException {
        BufferedImage x = ImageIO.read(a.toFile()), y = ImageIO.read(b.toFile());
        for (int j = 0; j < x.getHeight(); j++) {
            for (int i = 0; i < x.getWidth(); i++) {
                if (x.getRGB(i, j) != y.getRGB(i, j)) {
                    return false;
                }
            }
        }
        return true;
    }
}
