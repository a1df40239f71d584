package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.AtomicFiles;
import org.posegen.io.PoseIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.GlTestSupport;

/** --skinning contour, --blend and the rig's draw order, end to end. */
class SkinningOptionsTest {
    @TempDir
    Path dir;
    CliFixture cli;

    @BeforeEach
    void setUp() {
        cli = new CliFixture(dir);
    }

    @Test
    void weightsWithContourSkinning() throws IOException {
        Path out = dir.resolve("w.csv");
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--skinning", "contour",
                "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        assertTrue(cli.out.contains("contour"), cli.out);
        assertTrue(Files.readAllLines(out).size() > 100);
    }

    @Test
    void anUnknownBlendModeIsAUsageError() {
        cli.run("render", "--blend", "dual", "--out", dir.resolve("x.png").toString());
        assertEquals(2, cli.exit);
        assertTrue(cli.err.contains("linear, rigid"), cli.err);
    }

    @Test
    void renderAndAnimateWithRigidBlending() throws IOException {
        GlTestSupport.assumeGl();
        Path pose = dir.resolve("bend.json");
        PoseIO.write(pose, new Pose("bend", Map.of("upper_arm_r", 60.0, "lower_arm_r", 150.0)));
        Path out = dir.resolve("rigid.png");
        cli.run("render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--pose", pose.toString(),
                "--skinning", "contour", "--blend", "rigid", "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        assertEquals(400, ImageIO.read(out.toFile()).getWidth());
        cli.run("animate", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--to", pose.toString(),
                "--frames", "2", "--blend", "rigid", "--out", dir.resolve("frames").toString());
        assertEquals(0, cli.exit, cli.err);
        assertTrue(Files.exists(dir.resolve("frames/frame_0002.png")));
    }

    @Test
    void renderDrawsTheArmInFrontOrBehindByItsOrder() throws IOException {
        GlTestSupport.assumeGl();
        Path picture = dir.resolve("torso-arm.png");
        BufferedImage img = new BufferedImage(200, 200, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setColor(Color.BLUE);
        g.fillRect(80, 40, 40, 120);
        g.setColor(Color.RED);
        g.fillRect(120, 92, 70, 16);
        g.dispose();
        AtomicFiles.writePng(picture, img);
        Path pose = dir.resolve("across.json");
        PoseIO.write(pose, new Pose("across", Map.of("arm", 180.0)));
        for (int armOrder : new int[]{1, -1}) {
            Path rig = dir.resolve("rig" + armOrder + ".json");
            RigIO.write(rig, SkeletonData.of("torso-arm", List.of(
                    new BoneSpec("torso", null, 100, 150, 100, 50, Double.NaN, 0),
                    new BoneSpec("arm", "torso", 122, 100, 185, 100, Double.NaN, armOrder))));
            Path out = dir.resolve("order" + armOrder + ".png");
            cli.run("render", "--image", picture.toString(), "--rig", rig.toString(), "--pose", pose.toString(),
                    "--skinning", "contour", "--out", out.toString());
            assertEquals(0, cli.exit, cli.err);
            int rgb = ImageIO.read(out.toFile()).getRGB(95, 100);
            int red = (rgb >> 16) & 0xFF, blue = rgb & 0xFF;
            if (armOrder > 0) {
                assertTrue(red > 200 && blue < 50, "arm in front: " + Integer.toHexString(rgb));
            } else {
                assertTrue(blue > 200 && red < 50, "arm behind: " + Integer.toHexString(rgb));
            }
        }
    }
}
