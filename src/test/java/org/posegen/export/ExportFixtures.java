package org.posegen.export;

import java.nio.file.Path;
import java.util.List;

import org.posegen.animation.ResolvedClip;
import org.posegen.io.ClipIO;

import org.posegen.io.Home;
import org.posegen.io.PictureIO;
import org.posegen.io.PoseIO;
import org.posegen.parts.PartedCharacter;
import org.posegen.io.RigIO;
import org.posegen.skinning.BindSettings;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.TestRigs;

/** Characters the export tests write: the default one (from assets/, as the command line loads it) and a generated one. */
final class ExportFixtures {
    private ExportFixtures() {
    }

    /** The default character, bound with the default settings, in the rest pose. */
    static RiggedCharacter defaultCharacter() {
        return RiggedCharacter.bind(PictureIO.read(Home.defaultPicture()), RigIO.read(Home.defaultRig()), BindSettings.defaults());
    }

    /** The default character in a stored pose. */
    static RiggedCharacter defaultCharacter(String storedPose) {
        RiggedCharacter c = defaultCharacter();
        c.applyPose(PoseIO.read(PoseIO.locate(storedPose, Home.poseFolders())));
        return c;
    }

    /** The test biped over a generated 400x500 picture (another rig, picture and aspect than the default). */
    static RiggedCharacter testBiped() {
        var rig = TestRigs.biped();
        return RiggedCharacter.bind(TestRigs.pictureOf(rig, 400, 500), rig, BindSettings.defaults());
    }

    /** A test clip from src/test/resources/export (mix: every ease, a step, big turns; sway: a loop off the frame grid). */
    static ResolvedClip clip(String name, RiggedCharacter c) {
        try {
            Path file = Path.of(ExportFixtures.class.getResource("/export/test-" + name + ".json").toURI());
            return ClipIO.resolve(file, ClipIO.read(file), c.rig(), false);
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Posegen's own deformed vertices of the clip at time t (x y per vertex, picture pixels). */
    static float[] posegenAt(RiggedCharacter c, ResolvedClip rc, double t) {
        c.setToRest();
        c.setAngles(rc.sample(t));
        return c.positions().clone();
    }

    static ExportJob job(RiggedCharacter c, int influences, ResolvedClip... clips) {
        return new ExportJob(c, null, List.of(clips), influences);
    }

    static ExportJob job(RiggedCharacter c, int influences) {
        return new ExportJob(c, null, List.of(), influences);
    }

    /** A job with the character cut into its automatic parts. */
    static ExportJob partedJob(RiggedCharacter c, int influences, ResolvedClip... clips) {
        return new ExportJob(c, null, List.of(clips), influences, PartedCharacter.of(c));
    }

    /** Posegen's own deformed vertices of an export mesh (parts or canvas) for the clip at time t. */
    static float[] posegenAt(ExportMesh m, RiggedCharacter c, ResolvedClip rc, double t) {
        c.setToRest();
        c.setAngles(rc.sample(t));
        return m.posedPositions();
    }

    /** Largest distance between two x y arrays, in their units. */
    static double maxDistance(double[] a, float[] b) {
        double m = 0;
        for (int i = 0; i < b.length; i += 2) {
            m = Math.max(m, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1]));
        }
        return m;
    }
}
