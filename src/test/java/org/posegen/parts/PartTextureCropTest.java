package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.mesh.CanvasMesh;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;
import org.posegen.testutil.SharedRenderer;

/**
 * Part textures cropped to their parts' boxes: they hold every pixel the part shows, take memory in
 * proportion to the parts' areas, and render, through a real offscreen OpenGL context, exactly the
 * pixels the picture-sized textures rendered before (transparent outside the part).
 */
class PartTextureCropTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    /** Part p's texture as it was before the crop: picture-sized, transparent outside the crop. */
    private static BufferedImage whole(PartedCharacter pc, int p) {
        BufferedImage crop = pc.texture(p);
        BufferedImage out = new BufferedImage(pc.map().width(), pc.map().height(), BufferedImage.TYPE_INT_ARGB);
        int w = Math.min(crop.getWidth(), out.getWidth() - pc.textureX(p)), h = Math.min(crop.getHeight(), out.getHeight() - pc.textureY(p));
        out.setRGB(pc.textureX(p), pc.textureY(p), w, h, crop.getRGB(0, 0, w, h, null, 0, crop.getWidth()), 0, crop.getWidth());
        return out;
    }

    /**
     * Renders every part of {@code pc} as posed, with its cropped texture and with the picture-sized
     * one, at {@code scale}; returns {pixels drawn, pixels that differ, sum of premultiplied differences}.
     */
    private static double[] compare(PartedCharacter pc, double scale) {
        int w = pc.map().width(), h = pc.map().height();
        double[] out = new double[3];
        for (int p = 0; p < pc.partCount(); p++) {
            CanvasMesh m = pc.mesh(p);
            if (m.triangleCount() == 0) {
                continue;
            }
            GL.get().setTriangleOrder(pc.triangleOrder(p));
            BufferedImage cropped = GL.get().render(m, pc.positions(p), pc.texture(p), pc.textureX(p), pc.textureY(p),
                    null, scale, -40, -40, w + 80, h + 80, null);
            GL.get().setTriangleOrder(pc.triangleOrder(p));
            BufferedImage before = GL.get().render(m, pc.positions(p), whole(pc, p), -1, 0, null, scale, -40, -40, w + 80, h + 80, null);
            for (int y = 0; y < before.getHeight(); y++) {
                for (int x = 0; x < before.getWidth(); x++) {
                    int b = before.getRGB(x, y), c = cropped.getRGB(x, y);
                    out[0] += b != 0 || c != 0 ? 1 : 0;
                    out[1] += b != c ? 1 : 0;
                    out[2] += ArmRaise.premultipliedDiff(b, c);
                }
            }
        }
        return out;
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 0, 3})
    void atRestCroppedTexturesRenderExactlyThePixelsOfPictureSizedOnes(int variant) {
        PartedCharacter pc = PartedCharacter.of(PartedCharacterTest.character(variant));
        for (double scale : new double[]{1, 0.5, 1.7}) {
            double[] d = compare(pc, scale);
            assertTrue(d[0] > 1000, "pixels drawn at scale " + scale + ": " + d[0]);
            assertEquals(0, d[1], "pixels that differ at scale " + scale + " of " + d[0] + " drawn");
        }
    }

    /**
     * Posed, where a squeezed triangle reads a mipmap level that the picture's own size halves
     * unevenly (720 = 45 x 16: level 5 on), the driver resamples that level of the picture-sized
     * texture and a crop cannot reproduce it: on the default character a few pixels in ten thousand,
     * by a few levels. (A picture whose sides are not multiples of 16 reaches such levels sooner: the
     * 260 x 380 figures differ on about 1 % of the pixels at half size when bent.) At rest every pixel
     * is the same (above).
     */
    @Test
    void posedCroppedTexturesRenderThePixelsOfPictureSizedOnesUpToSqueezedSpots() {
        RiggedCharacter c = PartMapTest.defaultCharacter();
        PartedCharacter pc = PartedCharacter.of(c);
        Pose[] poses = {PartedCharacterTest.raiseRightArm(c, 330),
            new Pose("bend", Map.of("upper_arm_l", 200.0, "lower_arm_r", 300.0, "lower_leg_l", 290.0, "head", 250.0))};
        for (Pose pose : poses) {
            c.applyPose(pose);
            pc.deform();
            for (double scale : new double[]{1, 0.5, 0.3, 1.7}) {
                double[] d = compare(pc, scale);
                String what = pose.name() + " at scale " + scale + ": ";
                // measured: at most 0.14 % of the pixels drawn, mean 0.0016 levels
                assertTrue(d[1] <= 0.002 * d[0], what + d[1] + " of " + d[0] + " pixels differ");
                assertTrue(d[2] / d[0] <= 0.005, what + "mean difference " + d[2] / d[0]);
            }
        }
    }

    @Test
    void eachTextureHoldsEveryPixelItsPartShowsAndIsNoLargerThanItsBoxAligned() {
        RiggedCharacter c = PartMapTest.defaultCharacter();
        PartedCharacter pc = PartedCharacter.of(c);
        PartLayers layers = pc.layers();
        int w = pc.map().width(), h = pc.map().height();
        long texels = 0;
        for (int p = 0; p < pc.partCount(); p++) {
            BufferedImage t = pc.texture(p);
            int tx = pc.textureX(p), ty = pc.textureY(p);
            assertEquals(0, tx % PartedCharacter.TEXTURE_ALIGN);
            assertEquals(0, ty % PartedCharacter.TEXTURE_ALIGN);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int want = layers.pixel(p, x, y);
                    boolean inside = x >= tx && y >= ty && x < tx + t.getWidth() && y < ty + t.getHeight();
                    int got = inside ? t.getRGB(x - tx, y - ty) : 0;
                    assertEquals(want, got, "part " + p + " at " + x + "," + y);
                }
            }
            // no larger than the layer's box grown by a grid square and a pixel, then aligned, each side
            int grow = (int) Math.ceil((double) w / pc.mesh(p).columns()) + 1 + PartedCharacter.TEXTURE_ALIGN;
            assertTrue(t.getWidth() <= layers.boxWidth(p) + 2 * grow, "part " + p + " texture " + t.getWidth() + " wide");
            assertTrue(t.getHeight() <= layers.boxHeight(p) + 2 * grow, "part " + p + " texture " + t.getHeight() + " high");
            texels += (long) t.getWidth() * t.getHeight();
        }
        // the parts' textures together: a small multiple of the picture, not one picture per part
        assertTrue(texels < 2L * w * h, "texels in all part textures: " + texels + ", the picture has " + w * h);
    }
}
