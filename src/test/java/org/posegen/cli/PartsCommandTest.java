package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Set;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.PoseIO;
import org.posegen.skeleton.Pose;
import org.posegen.testutil.GlTestSupport;

/** The parts command and --parts on render. */
class PartsCommandTest {
    @TempDir
    Path dir;
    CliFixture cli;

    @BeforeEach
    void setUp() {
        cli = new CliFixture(dir);
    }

    @Test
    void partsWritesOneColourPerPartOverTheOpaquePixels() throws IOException {
        Path out = dir.resolve("map.png");
        cli.run("parts", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        BufferedImage map = ImageIO.read(out.toFile());
        BufferedImage pic = ImageIO.read(cli.picture.toFile());
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < map.getHeight(); y++) {
            for (int x = 0; x < map.getWidth(); x++) {
                int a = pic.getRGB(x, y) >>> 24, m = map.getRGB(x, y);
                assertEquals(a == 0 ? 0 : 255, m >>> 24, "map alpha at " + x + "," + y);
                if (a != 0) {
                    colours.add(m);
                }
            }
        }
        assertEquals(10, colours.size(), "the biped's ten parts");
        assertTrue(cli.out.contains("10 parts"), cli.out);
    }

    @Test
    void weightsWithPartsListEveryPartsVerticesSkinnedOnlyNearTheirOwnBones() throws IOException {
        Path plain = dir.resolve("w.csv"), parted = dir.resolve("wp.csv");
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", plain.toString());
        assertEquals(0, cli.exit, cli.err);
        cli.run("weights", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--parts", "auto", "--out", parted.toString());
        assertEquals(0, cli.exit, cli.err);
        java.util.List<String> a = Files.readAllLines(plain), b = Files.readAllLines(parted);
        assertTrue(b.get(0).startsWith("vertex,part,x,y,spine,"), b.get(0));
        assertTrue(b.size() > a.size(), "vertices along the cuts are duplicated: " + b.size() + " vs " + a.size());
        String[] header = b.get(0).split(",");
        int leg = java.util.Arrays.asList(header).indexOf("lower_leg_l");
        for (String row : b.subList(1, b.size())) {
            String[] f = row.split(",");
            double sum = 0;
            for (int k = 4; k < f.length; k++) {
                sum += Double.parseDouble(f[k]);
            }
            assertEquals(1, sum, 1e-4, row);
            if (f[1].startsWith("upper_arm")) {
                assertEquals(0, Double.parseDouble(f[leg]), 0, "an arm vertex weighted to a leg: " + row);
            }
        }
    }

    @Test
    void aRigMadeForAnotherPictureIsNotedNamingTheBonesOffThePicture() throws IOException {
        Path out = dir.resolve("map.png"), moved = dir.resolve("moved.rig.json");
        cli.run("parts", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        assertFalse(cli.err.contains("note"), "a rig over its picture gets no note: " + cli.err);
        var rig = org.posegen.io.RigIO.read(cli.rig);
        java.util.List<org.posegen.skeleton.BoneData> bones = new java.util.ArrayList<>();
        for (int b = 0; b < rig.boneCount(); b++) { // the whole rig shifted down past the picture's bottom, but the head
            var d = rig.bone(b);
            bones.add(d.name().equals("head") ? d : d.withPositions(d.startX(), d.startY() + 1000, d.endX(), d.endY() + 1000));
        }
        org.posegen.io.RigIO.write(moved, rig.withBones(bones));
        cli.run("parts", "--image", cli.picture.toString(), "--rig", moved.toString(), "--out", out.toString());
        assertEquals(0, cli.exit, "a note, not a refusal: " + cli.err);
        int n = rig.boneCount() - 1;
        assertTrue(cli.err.contains("posegen: note: " + moved + ": " + n + " of " + rig.boneCount() + " bones ("), cli.err);
        assertTrue(cli.err.contains("lie mostly outside biped.png's opaque area"), cli.err);
        assertFalse(cli.err.contains("head"), "the head is over the picture: " + cli.err);
        // a sword in the right hand that runs far out of the picture's opaque area: named, though its hilt is in the hand
        int hand = rig.indexOf("hand_r");
        var h = rig.bone(hand);
        double dx = h.endX() - h.startX(), dy = h.endY() - h.startY(), len = Math.hypot(dx, dy);
        java.util.List<org.posegen.skeleton.BoneData> armed = new java.util.ArrayList<>();
        for (int b = 0; b < rig.boneCount(); b++) {
            armed.add(rig.bone(b));
        }
        armed.add(h.withName("sword").withParent(hand).withPositions(h.endX(), h.endY(), h.endX() + 600 * dx / len, h.endY() + 600 * dy / len));
        Path sword = dir.resolve("sword.rig.json");
        org.posegen.io.RigIO.write(sword, rig.withBones(armed));
        cli.run("parts", "--image", cli.picture.toString(), "--rig", sword.toString(), "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        assertTrue(cli.err.contains(": 1 of " + armed.size() + " bones (sword) lie mostly outside"), cli.err);
    }

    @Test
    void aWrongPartsValueIsAUsageError() {
        cli.run("render", "--parts", "some", "--out", dir.resolve("x.png").toString());
        assertEquals(2, cli.exit);
        assertTrue(cli.err.contains("expected auto or none"), cli.err);
        assertTrue(Files.notExists(dir.resolve("x.png")));
    }

    @Test
    void partsNoneRendersExactlyAsWithoutTheOptionAndAutoDiffersOnlyWherePartsMove() throws IOException {
        GlTestSupport.assumeGl();
        Path pose = dir.resolve("up.json");
        PoseIO.write(pose, new Pose("up", java.util.Map.of("upper_arm_r", 60.0, "upper_leg_l", 250.0)));
        Path plain = dir.resolve("plain.png"), none = dir.resolve("none.png"), auto = dir.resolve("auto.png");
        String[] common = {"render", "--image", cli.picture.toString(), "--rig", cli.rig.toString(), "--pose", pose.toString()};
        cli.run(concat(common, "--out", plain.toString()));
        assertEquals(0, cli.exit, cli.err);
        cli.run(concat(common, "--parts", "none", "--out", none.toString()));
        assertEquals(0, cli.exit, cli.err);
        cli.run(concat(common, "--parts", "auto", "--out", auto.toString()));
        assertEquals(0, cli.exit, cli.err);
        BufferedImage a = ImageIO.read(plain.toFile()), b = ImageIO.read(none.toFile()), c = ImageIO.read(auto.toFile());
        int differ = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                assertEquals(a.getRGB(x, y), b.getRGB(x, y), "--parts none changed pixel " + x + "," + y);
                differ += a.getRGB(x, y) != c.getRGB(x, y) ? 1 : 0;
            }
        }
        assertTrue(differ > 0, "--parts auto renders the parts");
    }

    private static String[] concat(String[] a, String... b) {
        String[] out = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }
}
