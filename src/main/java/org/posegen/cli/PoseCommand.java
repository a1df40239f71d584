package org.posegen.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import org.posegen.io.Home;
import org.posegen.io.InputException;
import org.posegen.io.OutputTarget;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Mirror;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** Writes where every joint goes in a pose. */
@Command(name = "pose", mixinStandardHelpOptions = true,
        description = "Apply a pose (angles, then IK targets; --mirror mirrors it) to a rig and write the posed "
                + "skeleton in the rig format: every bone's posed start and end, same names and parents.")
final class PoseCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--image", paramLabel = "IMG",
            description = "The rig's picture. Without --rig, the biped is fitted to it automatically (as the fit command does) "
                    + "and posed; with --rig it is not needed: the skeleton alone decides where the joints go.")
    Path image;

    @Option(names = "--rig", paramLabel = "RIG.json", description = "Rig (default: the default character's; with --image, "
            + "the biped fitted to that picture).")
    Path rig;

    @Option(names = "--pose", required = true, paramLabel = "POSE.json|NAME", description = "Pose file or stored pose name.")
    String pose;

    @Option(names = "--mirror", description = "Mirror the pose: swap _l/_r bones, every angle a becomes 180 - a.")
    boolean mirror;

    @Option(names = "--partial", description = "A pose naming bones the rig lacks applies to the bones it has (else refused).")
    boolean partial;

    @Option(names = "--out", required = true, paramLabel = "POSED.json", description = "Output rig file.")
    Path out;

    @Override
    public Integer call() {
        Path rigFile = rig != null ? rig : Home.defaultRig();
        OutputTarget.file(out, ".json", rigFile, PoseArgs.file(pose), image); // before any work: never over an input
        SkeletonData data = rig == null && image != null ? FitCommand.fitNoting(image, PictureIO.read(image), spec.commandLine().getErr()).rig() : RigIO.read(rigFile);
        Pose p = PoseArgs.forRig(pose, data, partial, spec.commandLine().getErr());
        Skeleton sk = new Skeleton(data);
        PoseArgs.apply(p, sk, pose);
        if (mirror) {
            Mirror.apply(sk);
        }
        List<BoneData> posed = new ArrayList<>();
        for (int b = 0; b < data.boneCount(); b++) {
            posed.add(data.bone(b).withPositions(sk.startX(b), sk.startY(b), sk.endX(b), sk.endY(b)));
        }
        SkeletonData result;
        try {
            result = data.withBones(posed);
        } catch (SkeletonException e) {
            throw new InputException(PoseArgs.file(pose), "the posed skeleton is not valid: " + e.getMessage(), e);
        }
        RigIO.write(out, result);
        System.out.println("wrote " + out + " (" + data.boneCount() + " bones posed" + (mirror ? ", mirrored" : "") + ")");
        return 0;
    }
}
