package org.posegen.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.posegen.skinning.BindSettings;
import org.posegen.render.RenderStyle;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.SharedRenderer;
import org.posegen.testutil.TestRigs;

/** The whole path, picture to posed pixels, through a real offscreen OpenGL context. */
class PosedRenderTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();
    private final SkeletonData rig = TestRigs.biped();
    private final BufferedImage picture = TestRigs.pictureOf(rig, 400, 500);

    @Test
    void restPoseRendersThePictureBack() {
        for (SkinningMethod m : SkinningMethod.values()) {
            RiggedCharacter c = RiggedCharacter.bind(picture, rig, BindSettings.defaults().withMethod(m));
            BufferedImage out = GL.get().render(c.mesh(), c.positions(), c.picture(), new RenderStyle(), 1, null);
            assertEquals(400, out.getWidth());
            assertEquals(500, out.getHeight());
            int bad = 0;
            for (int y = 0; y < 500; y++) {
                for (int x = 0; x < 400; x++) {
                    int a = picture.getRGB(x, y), b = out.getRGB(x, y);
                    int da = Math.abs((a >>> 24) - (b >>> 24));
                    if (da > 2) {
                        bad++;
                    } else if ((a >>> 24) > 200) {
                        for (int s = 0; s < 24; s += 8) {
                            if (Math.abs(((a >> s) & 255) - ((b >> s) & 255)) > 3) {
                                bad++;
                                break;
                            }
                        }
                    }
                }
            }
            assertEquals(0, bad, m + ": pixels differing from the source");
        }
    }

    @Test
    void raisingTheArmMovesTheArmsPixelsAndLeavesTheHead() {
        RiggedCharacter c = RiggedCharacter.bind(picture, rig, BindSettings.defaults());
        BufferedImage rest = GL.get().render(c.mesh(), c.positions(), c.picture(), new RenderStyle(), 1, null);
        c.applyPose(new Pose("up", Map.of("upper_arm_r", 90.0, "lower_arm_r", 90.0)));
        BufferedImage posed = GL.get().render(c.mesh(), c.positions(), c.picture(), new RenderStyle(), 1, null);

        BoneData lower = rig.bone(rig.indexOf("lower_arm_r"));
        int mx = (int) ((lower.startX() + lower.endX()) / 2), my = (int) ((lower.startY() + lower.endY()) / 2);
        assertTrue(alpha(rest, mx, my) > 200, "the forearm is there at rest");
        assertTrue(alpha(posed, mx, my) < 20, "the forearm has left its rest place");
        // the raised forearm now stands above the right shoulder joint: x of the upper arm's start
        int sx = (int) c.skeleton().startX(rig.indexOf("lower_arm_r"));
        int sy = (int) c.skeleton().startY(rig.indexOf("lower_arm_r"));
        double ex = c.skeleton().endX(rig.indexOf("lower_arm_r")), ey = c.skeleton().endY(rig.indexOf("lower_arm_r"));
        int px = (int) ((sx + ex) / 2), py = (int) ((sy + ey) / 2);
        assertTrue(py < 100, "the forearm points up: " + py);
        assertEquals(rgb(rest, mx, my), rgb(posed, px, py), 60, "forearm colour moved with it");

        // the head (and the other arm) are untouched
        BoneData head = rig.bone(rig.indexOf("head"));
        for (int y = (int) head.endY(); y < head.startY(); y++) {
            for (int x = 185; x <= 215; x++) {
                assertEquals(rest.getRGB(x, y), posed.getRGB(x, y), "head pixel " + x + "," + y);
            }
        }
        BoneData otherHand = rig.bone(rig.indexOf("lower_arm_l"));
        assertEquals(rest.getRGB((int) otherHand.endX() + 5, (int) otherHand.endY()),
                posed.getRGB((int) otherHand.endX() + 5, (int) otherHand.endY()));
    }

    @Test
    void exportKeepsTransparency() {
        RiggedCharacter c = RiggedCharacter.bind(picture, rig, BindSettings.defaults());
        c.applyPose(new Pose("w", Map.of("upper_arm_l", 200.0)));
        BufferedImage out = GL.get().render(c.mesh(), c.positions(), c.picture(), new RenderStyle(), 1, null);
        assertEquals(0, alpha(out, 2, 2), "background stays transparent");
        assertEquals(0, alpha(out, 399, 499));
    }

    private static int alpha(BufferedImage img, int x, int y) {
        return img.getRGB(x, y) >>> 24;
    }

    /** Sum of the absolute RGB channel values, as one number to compare colours roughly. */
    private static double rgb(BufferedImage img, int x, int y) {
        int p = img.getRGB(x, y);
        return ((p >> 16) & 255) + ((p >> 8) & 255) + (p & 255);
    }
}
