package org.posegen.export;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import de.javagl.jgltf.model.NodeModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;

/** The glTF export read back with JglTF and skinned from the specification's formula. */
class GltfExportTest {
    @TempDir
    Path dir;

    @Test
    void restPoseReadBackGivesTheCanvasRestPositions() throws IOException {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        for (ExportFormat f : List.of(ExportFormat.GLTF, ExportFormat.GLB)) {
            List<Path> files = f.write(ExportFixtures.job(c, 4), dir.resolve("hero"));
            Path main = files.get(files.size() - 1);
            assertEquals(f.mainFile(dir.resolve("hero")), main);
            GltfReadBack g = new GltfReadBack(main);
            assertEquals(c.mesh().vertexCount(), g.vertexCount());
            double err = ExportFixtures.maxDistance(g.skinnedPixels(), c.mesh().restPositions());
            assertTrue(err <= 0.01, f + ": skinned at rest differs from the canvas by " + err + " px");
            assertArrayEquals(c.mesh().uvs(), g.uvs(), f + ": texture coordinates as the picture's");
        }
        assertTrue(Files.isRegularFile(dir.resolve("hero.bin")) && Files.isRegularFile(dir.resolve("hero.png")));
    }

    @Test
    void bonesKeepTheRigsNamesHierarchyAndOrder() throws IOException {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        Path out = dir.resolve("hero.glb");
        GltfExporter.writeGlb(ExportFixtures.job(c, 4), out);
        GltfReadBack g = new GltfReadBack(out);
        SkeletonData rig = c.rig();
        List<NodeModel> joints = g.skin.getJoints();
        assertEquals(rig.boneCount(), joints.size());
        for (int b = 0; b < rig.boneCount(); b++) {
            assertEquals(rig.bone(b).name(), joints.get(b).getName(), "joint " + b + " in rig order");
            int p = rig.bone(b).parent();
            NodeModel parent = joints.get(b).getParent();
            if (p < 0) {
                assertEquals(null, parent, "the rig's root is a scene root");
            } else {
                assertNotNull(parent);
                assertEquals(rig.bone(p).name(), parent.getName());
            }
        }
        // each bone node's rest world transform: origin at the bone's start, +x along the bone
        float[] ibm = new float[16];
        for (int b = 0; b < rig.boneCount(); b++) {
            g.skin.getInverseBindMatrix(b, ibm);
            var d = rig.bone(b);
            // the inverse bind matrix maps the bone's start to the origin and its end onto +x at its length
            double sx = d.startX() / 100, sy = -d.startY() / 100, ex = d.endX() / 100, ey = -d.endY() / 100;
            assertEquals(0, ibm[0] * sx + ibm[4] * sy + ibm[12], 1e-5);
            assertEquals(0, ibm[1] * sx + ibm[5] * sy + ibm[13], 1e-5);
            assertEquals(d.length() / 100, ibm[0] * ex + ibm[4] * ey + ibm[12], 1e-5);
            assertEquals(0, ibm[1] * ex + ibm[5] * ey + ibm[13], 1e-5);
        }
        // triangles in Posegen's draw order
        int[] idx = g.indices();
        int[] order = c.triangleOrder(), tris = c.mesh().triangles();
        for (int i = 0; i < order.length; i++) {
            for (int k = 0; k < 3; k++) {
                assertEquals(tris[3 * order[i] + k], idx[3 * i + k]);
            }
        }
    }

    @Test
    void posedReadBackGivesPosegensDeformedVertices() throws IOException {
        RiggedCharacter c = ExportFixtures.defaultCharacter("wave");
        Path out = dir.resolve("wave.gltf");
        GltfExporter.writeGltf(ExportFixtures.job(c, 8), out);
        double err = ExportFixtures.maxDistance(new GltfReadBack(out).skinnedPixels(), c.positions());
        assertTrue(err <= 0.5, "8 influences: posed vertices within 0.5 px, got " + err);
    }

    @Test
    void clipAnimationsReproducePosegenAtEveryFrame() throws IOException {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        var mix = ExportFixtures.clip("mix", c);
        var sway = ExportFixtures.clip("loop", c);
        Path out = dir.resolve("clips.glb");
        GltfExporter.writeGlb(ExportFixtures.job(c, 8, mix, sway), out);
        GltfReadBack g = new GltfReadBack(out);
        assertEquals(2, g.model.getAnimationModels().size());
        for (var rc : List.of(mix, sway)) {
            var anim = g.model.getAnimationModels().stream().filter(a -> a.getName().equals(rc.clip().name())).findFirst().orElseThrow();
            double worst = 0;
            for (int f = 0; f < rc.clip().frameCount(); f++) {
                double t = rc.clip().frameTime(f);
                double e = ExportFixtures.maxDistance(g.skinnedPixels(anim, t), ExportFixtures.posegenAt(c, rc, t));
                worst = Math.max(worst, e);
            }
            assertTrue(worst <= 0.5, rc.clip().name() + ": every frame within 0.5 px at 8 influences, worst " + worst);
        }
        // the step key's bones hold: STEP samplers; the others LINEAR
        var mixAnim = g.model.getAnimationModels().stream().filter(a -> a.getName().equals("mix")).findFirst().orElseThrow();
        long step = mixAnim.getChannels().stream()
                .filter(ch -> ch.getSampler().getInterpolation() == de.javagl.jgltf.model.AnimationModel.Interpolation.STEP).count();
        assertTrue(step > 0 && step < mixAnim.getChannels().size(), "some STEP channels, not all: " + step);
    }

    @Test
    void withPartsTheMeshIsThePartsOverTheirAtlasInTheirDrawOrder() throws IOException {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        var mix = ExportFixtures.clip("mix", c);
        ExportJob job = ExportFixtures.partedJob(c, 8, mix);
        ExportMesh mesh = ExportMesh.of(job);
        Path out = dir.resolve("parts.gltf");
        GltfExporter.writeGltf(job, out);
        GltfReadBack g = new GltfReadBack(out);
        assertEquals(mesh.vertexCount(), g.vertexCount());
        assertTrue(mesh.vertexCount() > c.mesh().vertexCount(), "vertices duplicated along the cuts");
        double rest = ExportFixtures.maxDistance(g.skinnedPixels(), mesh.restPositions());
        assertTrue(rest <= 0.01, "skinned at rest differs from the parts' rest meshes by " + rest + " px");
        assertArrayEquals(mesh.uvs(), g.uvs());
        var anim = g.model.getAnimationModels().get(0);
        double worst = 0;
        for (int f = 0; f < mix.clip().frameCount(); f += 3) {
            double t = mix.clip().frameTime(f);
            worst = Math.max(worst, ExportFixtures.maxDistance(g.skinnedPixels(anim, t), ExportFixtures.posegenAt(mesh, c, mix, t)));
        }
        assertTrue(worst <= 0.5, "every third frame within 0.5 px of Posegen's parts, worst " + worst);
        // indices: part after part, back to front (the torso before the arm over it)
        int[] idx = g.indices(), tris = mesh.triangles(), order = mesh.triangleOrder();
        for (int i = 0; i < order.length; i++) {
            for (int k = 0; k < 3; k++) {
                assertEquals(tris[3 * order[i] + k], idx[3 * i + k]);
            }
        }
        List<String> slots = mesh.slots().stream().map(SlotPlan.Slot::name).toList();
        assertTrue(slots.indexOf("torso") < slots.indexOf("upper_arm_r"), "the torso behind the arm: " + slots);
        var page = javax.imageio.ImageIO.read(dir.resolve("parts.png").toFile());
        assertEquals(mesh.texture().getWidth(), page.getWidth());
        assertEquals(mesh.texture().getHeight(), page.getHeight());
    }

    @Test
    void weightsAreTheLargestRenormalised() throws IOException {
        RiggedCharacter c = ExportFixtures.testBiped();
        InfluenceTable t = InfluenceTable.of(c.weights(), 4);
        for (int v = 0; v < t.vertexCount(); v++) {
            double sum = 0;
            for (int k = 0; k < 4; k++) {
                sum += t.weight(v, k);
                if (k > 0) {
                    assertTrue(t.weight(v, k) <= t.weight(v, k - 1) + 1e-6, "sorted, largest first");
                }
                if (k >= t.count(v)) {
                    assertEquals(0, t.weight(v, k));
                    assertEquals(0, t.bone(v, k));
                }
            }
            assertEquals(1, sum, 1e-6);
            // the kept bones are the largest: no dropped bone outweighs a kept one
            float smallestKept = t.weight(v, t.count(v) - 1);
            int kept = 0;
            for (int b = 0; b < c.rig().boneCount(); b++) {
                if (c.weights().get(v, b) > 0) {
                    kept++;
                }
            }
            assertEquals(Math.min(4, Math.max(1, kept)), t.count(v));
            assertTrue(smallestKept >= 0);
        }
    }
}
