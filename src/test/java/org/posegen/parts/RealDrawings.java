package org.posegen.parts;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Map;

import org.posegen.io.PictureIO;
import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;

/**
 * The arm raise on real public-domain drawings (src/test/resources/parts, see its README) whose
 * arms touch the body, with rigs placed by hand. Their true arm is not known, so the arm is the part
 * map's upper arm and forearm with hand of that side; stray pixels are, as in {@link ArmRaise},
 * pixels opaque after the move outside the rest silhouette (grown by 1 px) and outside that arm
 * turned about the shoulder to its posed place (grown by 2 px), as a share of the arm's area.
 */
final class RealDrawings {
    /**
     * A drawing, its joints (placed by hand on a 20 px grid, in {@link Biped#JOINTS} order, x y each:
     * the fit does not find an arm that lies along the body), the arm raised and the absolute angle
     * it is raised to (degrees counter-clockwise, 270 = hanging).
     */
    record Case(String file, String what, double[] joints, String upperArm, double angle) {
    }

    static final Case[] CASES = {
        new Case("doctor.png", "doctor, her left hand on her coat (Gerald G., public domain)", new double[]{
            120, 430, 118, 165, 118, 143, 120, 2,
            78, 182, 48, 290, 38, 352, 6, 396,
            188, 182, 215, 303, 135, 328, 88, 342,
            100, 445, 120, 590, 123, 655, 82, 695,
            150, 445, 168, 590, 185, 660, 215, 688}, "upper_arm_r", 330),
        new Case("police.png", "police officer, hands on hips (Gerald G., public domain)", new double[]{
            140, 355, 135, 175, 135, 160, 130, 8,
            65, 195, 10, 258, 75, 325, 95, 350,
            200, 195, 232, 255, 200, 325, 195, 358,
            115, 370, 125, 520, 120, 650, 116, 695,
            170, 370, 170, 520, 185, 640, 235, 655}, "upper_arm_r", 330),
    };

    /** Transparent pixels added round each drawing (three times as many on the right, where the arm is raised). */
    static final int MARGIN = 40;

    record Result(double stray, BufferedImage rest, BufferedImage posed) {
    }

    private RealDrawings() {
    }

    static RiggedCharacter character(Case k) {
        try {
            BufferedImage drawn = PictureIO.read(Path.of(RealDrawings.class.getResource("/parts/" + k.file()).toURI()));
            // room for the raised arm: MARGIN transparent pixels round the drawing, three times that on the right
            BufferedImage pic = new BufferedImage(drawn.getWidth() + 4 * MARGIN, drawn.getHeight() + 2 * MARGIN, BufferedImage.TYPE_INT_ARGB);
            java.awt.Graphics2D g = pic.createGraphics();
            g.drawImage(drawn, MARGIN, MARGIN, null);
            g.dispose();
            double[] j = k.joints().clone();
            for (int i = 0; i < j.length; i++) {
                j[i] += MARGIN;
            }
            SkeletonData rig = Biped.rig(j);
            return RiggedCharacter.bind(pic, rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static Result measure(OffscreenRenderer r, Case k, boolean parts) {
        RiggedCharacter c = character(k);
        PartMap map = Parts.map(c);
        PartedCharacter pc = parts ? PartedCharacter.of(c, map) : null;
        BufferedImage rest = ArmRaise.render(r, c, pc);
        SkeletonData rig = c.rig();
        int upper = rig.indexOf(k.upperArm());
        double restAngle = Math.toDegrees(Math.atan2(-(rig.bone(upper).endY() - rig.bone(upper).startY()),
                rig.bone(upper).endX() - rig.bone(upper).startX()));
        c.applyPose(new Pose("raise", Map.of(k.upperArm(), k.angle())));
        BufferedImage posed = ArmRaise.render(r, c, pc);
        int w = rest.getWidth(), h = rest.getHeight();
        PartGroups g = map.groups();
        int pu = g.partOf(upper), pf = g.partOf(rig.bone(upper).parent() < 0 ? upper : childOf(rig, upper));
        boolean[] arm = new boolean[w * h], sil = new boolean[w * h];
        int area = 0;
        for (int i = 0; i < w * h; i++) {
            int l = map.labels()[i];
            arm[i] = l == pu || l == pf;
            area += arm[i] ? 1 : 0;
            sil[i] = (c.picture().getRGB(i % w, i / w) >>> 24) >= 128;
        }
        // ArmRaise.turned turns from hanging (270°); here from the arm's own rest angle
        boolean[] armPosed = ArmRaise.dilate(ArmRaise.turned(arm, w, h, rig.bone(upper).startX(), rig.bone(upper).startY(),
                270 + k.angle() - restAngle), w, h, 2);
        sil = ArmRaise.dilate(sil, w, h, 1);
        int stray = 0;
        for (int i = 0; i < w * h; i++) {
            if ((posed.getRGB(i % w, i / w) >>> 24) >= 128 && !sil[i] && !armPosed[i]) {
                stray++;
            }
        }
        return new Result((double) stray / area, rest, posed);
    }

    private static int childOf(SkeletonData rig, int bone) {
        for (int b = 0; b < rig.boneCount(); b++) {
            if (rig.bone(b).parent() == bone) {
                return b;
            }
        }
        return bone;
    }
}
