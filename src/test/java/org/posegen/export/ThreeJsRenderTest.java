package org.posegen.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.animation.ResolvedClip;
import org.posegen.render.OffscreenRenderer;
import org.posegen.render.PartsRender;
import org.posegen.render.RenderStyle;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.GlTestSupport;
import org.posegen.testutil.NodeTools;

/**
 * The exported .glb as a new user would load it: three.js's GLTFLoader in headless Chromium
 * (src/test/js/render-three.js), the character posed at a clip's middle frame and rendered with an
 * orthographic camera over the picture; its silhouette matches Posegen's own render of that frame.
 * The two pictures are kept in target/export-threejs/ to look at.
 */
class ThreeJsRenderTest {
    static final Path CHROMIUM = Path.of(System.getenv().getOrDefault("CHROMIUM", "/usr/bin/chromium"));

    @BeforeEach
    void needChromiumAndGl() {
        NodeTools.assumeModule("three");
        if (!Files.isExecutable(CHROMIUM)) {
            String why = "Chromium is not installed at " + CHROMIUM + " (Debian package chromium)";
            if ("1".equals(System.getenv(NodeTools.REQUIRE_NODE_ENV))) {
                Assertions.fail(why + " and " + NodeTools.REQUIRE_NODE_ENV + "=1");
            }
            Assumptions.assumeTrue(false, why + "; set " + NodeTools.REQUIRE_NODE_ENV + "=1 to make this a failure");
        }
        GlTestSupport.assumeGl();
    }

    @Test
    void threeJsShowsTheSameSilhouetteAtTheClipsMiddleFrame() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        ResolvedClip rc = ExportFixtures.clip("mix", c);
        compare("hero", new ExportJob(c, null, List.of(rc), ExportJob.DEFAULT_INFLUENCES), rc);
    }

    @Test
    void withPartsThreeJsShowsTheSameSilhouetteAsPosegensParts() throws Exception {
        RiggedCharacter c = ExportFixtures.defaultCharacter();
        ResolvedClip rc = ExportFixtures.clip("mix", c);
        compare("parts", ExportFixtures.partedJob(c, ExportJob.DEFAULT_INFLUENCES, rc), rc);
    }

    /** Exports the job as NAME.glb, renders the clip's middle frame in three.js and in Posegen, and compares the silhouettes. */
    private static void compare(String name, ExportJob job, ResolvedClip rc) throws Exception {
        RiggedCharacter c = job.character();
        Path dir = Path.of("target", "export-threejs").toAbsolutePath();
        Files.createDirectories(dir);
        Path glb = dir.resolve(name + ".glb");
        GltfExporter.writeGlb(job, glb);
        int frame = rc.clip().frameCount() / 2;
        double t = rc.clip().frameTime(frame);
        int w = c.picture().getWidth(), h = c.picture().getHeight();
        Path three = dir.resolve(name + "-threejs-frame" + frame + ".png");
        Files.deleteIfExists(three);
        NodeTools.run("render-three.js", List.of(glb.toString(), "" + w, "" + h, three.toString(), rc.clip().name(), "" + t), 180);
        BufferedImage theirs = ImageIO.read(three.toFile());
        assertEquals(w, theirs.getWidth());
        assertEquals(h, theirs.getHeight());

        c.setToRest();
        c.setAngles(rc.sample(t));
        BufferedImage ours;
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            if (job.parts() != null) {
                job.parts().deform();
                ours = PartsRender.render(r, job.parts(), new RenderStyle(), 1.0);
            } else {
                r.setTriangleOrder(c.triangleOrder());
                ours = r.render(c.mesh(), c.positions(), c.picture(), new RenderStyle(), 1.0, null);
            }
        }
        ImageIO.write(ours, "png", dir.resolve(name + "-posegen-frame" + frame + ".png").toFile());
        long both = 0, either = 0, theirsOpaque = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                boolean a = (theirs.getRGB(x, y) >>> 24) >= 128, b = (ours.getRGB(x, y) >>> 24) >= 128;
                both += a && b ? 1 : 0;
                either += a || b ? 1 : 0;
                theirsOpaque += a ? 1 : 0;
            }
        }
        double iou = (double) both / either;
        System.out.printf("%s: three.js vs Posegen silhouette at %s frame %d (t = %.3f s): IoU %.4f, %d px opaque in three.js%n",
                name, rc.clip().name(), frame, t, iou, theirsOpaque);
        assertTrue(theirsOpaque > 0.05 * w * h, "three.js drew the character: " + theirsOpaque + " opaque pixels");
        assertTrue(iou >= 0.95, "silhouette IoU " + iou);
    }
}
