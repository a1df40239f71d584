package org.posegen.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.PoseIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Mirror;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;

/** posegen pose: the posed skeleton in the rig format (no OpenGL needed). */
class PoseCommandTest {
    @TempDir
    Path dir;

    static final SkeletonData RIG = RigIO.read(Path.of("assets/character.rig.json"));

    @Test
    void writesEveryBonesPosedStartAndEnd() {
        CliFixture cli = new CliFixture(dir);
        Path out = dir.resolve("posed.json");
        cli.run("pose", "--pose", "wave", "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        SkeletonData posed = RigIO.read(out);
        Skeleton sk = new Skeleton(RIG);
        PoseIO.read(Path.of("poses/wave.json")).applyTo(sk);
        assertEquals(RIG.boneCount(), posed.boneCount());
        for (int b = 0; b < RIG.boneCount(); b++) {
            BoneData p = posed.bone(b);
            assertEquals(RIG.bone(b).name(), p.name());
            assertEquals(RIG.bone(b).parent(), p.parent());
            assertEquals(sk.startX(b), p.startX(), 1e-3);
            assertEquals(sk.endY(b), p.endY(), 1e-3);
        }
        // the raised right hand is above the shoulder
        assertTrue(posed.bone(posed.indexOf("hand_r")).endY() < posed.bone(posed.indexOf("shoulder_r")).endY() - 100);
    }

    @Test
    void aPictureWithoutARigIsFittedAndPosed() {
        CliFixture cli = new CliFixture(dir);
        java.awt.image.BufferedImage picture = org.posegen.io.PictureIO.read(Path.of("src/test/resources/fit/kid.png"));
        Path out = dir.resolve("kid.posed.json");
        cli.run("pose", "--image", "src/test/resources/fit/kid.png", "--pose", "wave", "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        SkeletonData fitted = org.posegen.skeleton.fit.BipedFit.fit(picture).rig(), posed = RigIO.read(out);
        Skeleton sk = new Skeleton(fitted);
        PoseIO.read(Path.of("poses/wave.json")).applyTo(sk);
        for (int b = 0; b < fitted.boneCount(); b++) {
            assertEquals(sk.endX(b), posed.bone(b).endX(), 1e-3, fitted.bone(b).name());
            assertEquals(sk.endY(b), posed.bone(b).endY(), 1e-3, fitted.bone(b).name());
        }
        // the kid's rig, not the default character's (whose pelvis is at 320, 400 in a 640x720 picture)
        assertTrue(Math.hypot(posed.bone(0).startX() - RIG.bone(0).startX(), posed.bone(0).startY() - RIG.bone(0).startY()) > 50,
                posed.bone(0).startX() + ", " + posed.bone(0).startY());
    }

    @Test
    void mirroredAndIkTargetedPoses() throws IOException {
        CliFixture cli = new CliFixture(dir);
        Path out = dir.resolve("m.json");
        cli.run("pose", "--rig", "assets/character.rig.json", "--pose", "wave", "--mirror", "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        SkeletonData posed = RigIO.read(out);
        assertTrue(posed.bone(posed.indexOf("hand_l")).endY() < posed.bone(posed.indexOf("shoulder_l")).endY() - 100,
                "the mirrored wave raises the left hand");
        Skeleton sk = new Skeleton(RIG);
        PoseIO.read(Path.of("poses/wave.json")).applyTo(sk);
        Mirror.apply(sk);
        int hand = RIG.indexOf("hand_l");
        assertEquals(sk.endX(hand), posed.bone(hand).endX(), 1e-3);

        Path reach = dir.resolve("reach.json");
        Files.writeString(reach, "{\"name\": \"reach\", \"targets\": {\"lower_arm_r\": [520, 120]}}");
        cli.run("pose", "--pose", reach.toString(), "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        BoneData forearm = RigIO.read(out).bone(RIG.indexOf("lower_arm_r"));
        assertEquals(0, Math.hypot(forearm.endX() - 520, forearm.endY() - 120), 0.5, "the forearm ends at the target");
    }

    @Test
    void posesNamingBonesTheRigLacksNeedPartial() {
        CliFixture cli = new CliFixture(dir);
        Path pose = dir.resolve("tail.json");
        PoseIO.write(pose, new Pose("tail", Map.of("tail", 10.0, "head", 80.0)));
        Path out = dir.resolve("o.json");
        cli.run("pose", "--pose", pose.toString(), "--out", out.toString());
        assertEquals(1, cli.exit);
        assertTrue(cli.err.contains(pose.toString()) && cli.err.contains("'tail'") && cli.err.contains("--partial"), cli.err);
        assertFalse(Files.exists(out));
        cli.run("pose", "--pose", pose.toString(), "--partial", "--out", out.toString());
        assertEquals(0, cli.exit, cli.err);
        assertTrue(cli.err.contains("left out: tail"), cli.err);
        assertEquals(Math.toRadians(80), new Skeleton(RigIO.read(out)).angle(RIG.indexOf("head")), 1e-4);
    }
}
