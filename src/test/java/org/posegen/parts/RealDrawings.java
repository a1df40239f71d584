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
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;

/**
 * The arm raise on real public-domain drawings (src/test/resources/parts, see its README) whose
 * arms touch the body, with rigs placed by hand or fitted automatically ({@link Rig}), against their true part maps ({@link RealDrawingTruth}):
 * each automatic part's overlap with the true one (intersection over union), and stray pixels as in
 * {@link ArmRaise}: pixels opaque after the move outside the rest silhouette (grown by 1 px) and
 * outside the true arm (upper arm and forearm with hand of that side) turned about the shoulder to
 * its posed place (grown by 2 px), as a share of the true arm's area; and torn pixels as in
 * {@link ArmRaise#torn}: of the pixels the truth gives to the parts that did not move (all but that
 * arm), off the true arm at rest and at its posed place, the ones transparent after the move, as a
 * share of the true arm's area.
 */
final class RealDrawings {
    /**
     * A drawing, its joints (placed by hand on a 20 px grid, in {@link Biped#JOINTS} order, x y each:
     * the fit does not find an arm that lies along the body), the arm raised and the absolute angle
     * it is raised to (degrees counter-clockwise, 270 = hanging).
     */
    record Case(String file, String what, double[] joints, String upperArm, double angle) {
        /** The same drawing with the arm raised to {@code degrees} instead. */
        Case raisedTo(double degrees) {
            return new Case(file, what, joints, upperArm, degrees);
        }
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

    /**
     * Stray share, each part's intersection over union with the truth (by part number), that of each
     * whole arm (upper arm and forearm with hand together, by side "l" and "r"), the renders.
     */
    record Result(double stray, double torn, double[] iou, Map<String, Double> arms, BufferedImage rest, BufferedImage posed,
                  boolean[] tornPixels) {
        double armIou(String side) {
            return arms.get(side);
        }
    }

    private RealDrawings() {
    }

    /** The hand-placed joints of the drawing {@code file}, in its own pixels. */
    static double[] joints(String file) {
        for (Case k : CASES) {
            if (k.file().equals(file)) {
                return k.joints().clone();
            }
        }
        throw new IllegalArgumentException("no real drawing " + file);
    }

    /** Where a case's rig comes from: the joints placed by hand, or the automatic fit ({@link BipedFit}) of the padded picture. */
    enum Rig {
        HAND, FITTED
    }

    static RiggedCharacter character(Case k) {
        return character(k, Rig.HAND);
    }

    static RiggedCharacter character(Case k, Rig how) {
        try {
            BufferedImage drawn = PictureIO.read(Path.of(RealDrawings.class.getResource("/parts/" + k.file()).toURI()));
            // room for the raised arm: MARGIN transparent pixels round the drawing, three times that on the right
            BufferedImage pic = new BufferedImage(drawn.getWidth() + 4 * MARGIN, drawn.getHeight() + 2 * MARGIN, BufferedImage.TYPE_INT_ARGB);
            java.awt.Graphics2D g = pic.createGraphics();
            g.drawImage(drawn, MARGIN, MARGIN, null);
            g.dispose();
            SkeletonData rig;
            if (how == Rig.FITTED) {
                rig = BipedFit.fit(pic).rig();
            } else {
                double[] j = k.joints().clone();
                for (int i = 0; i < j.length; i++) {
                    j[i] += MARGIN;
                }
                rig = Biped.rig(j);
            }
            return RiggedCharacter.bind(pic, rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static Result measure(OffscreenRenderer r, Case k, boolean parts) {
        return measure(r, k, Rig.HAND, parts);
    }

    static Result measure(OffscreenRenderer r, Case k, Rig how, boolean parts) {
        RiggedCharacter c = character(k, how);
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
        short[] truth = RealDrawingTruth.labels(k, c.picture(), g);
        boolean[] arm = new boolean[w * h], sil = new boolean[w * h], still = new boolean[w * h];
        int area = 0;
        for (int i = 0; i < w * h; i++) {
            int l = truth[i];
            arm[i] = l == pu || l == pf;
            sil[i] = (c.picture().getRGB(i % w, i / w) >>> 24) >= 128;
            still[i] = sil[i] && !arm[i];
            area += arm[i] ? 1 : 0;
        }
        // ArmRaise.turned turns from hanging (270°); here from the arm's own rest angle
        boolean[] armTurned = ArmRaise.turned(arm, w, h, rig.bone(upper).startX(), rig.bone(upper).startY(), 270 + k.angle() - restAngle);
        boolean[] armPosed = ArmRaise.dilate(armTurned, w, h, 2);
        sil = ArmRaise.dilate(sil, w, h, 1);
        int stray = 0;
        for (int i = 0; i < w * h; i++) {
            if ((posed.getRGB(i % w, i / w) >>> 24) >= 128 && !sil[i] && !armPosed[i]) {
                stray++;
            }
        }
        Map<String, Double> arms = new java.util.HashMap<>();
        for (String side : new String[]{"l", "r"}) {
            int u = g.partOf(rig.indexOf("upper_arm_" + side)), f = g.partOf(rig.indexOf("lower_arm_" + side));
            short[] a = new short[w * h], t = new short[w * h];
            for (int i = 0; i < w * h; i++) {
                a[i] = (short) (map.labels()[i] == u || map.labels()[i] == f ? 1 : 0);
                t[i] = (short) (truth[i] == u || truth[i] == f ? 1 : 0);
            }
            arms.put(side, iou(a, t, 2)[1]);
        }
        return new Result((double) stray / area, ArmRaise.torn(still, arm, armTurned, posed), iou(map.labels(), truth, g.partCount()), arms,
                rest, posed, ArmRaise.tornPixels(still, arm, armTurned, posed));
    }

    /** Per part the pixels both maps give it over the pixels either gives it. */
    static double[] iou(short[] labels, short[] truth, int parts) {
        long[] both = new long[parts], either = new long[parts];
        for (int i = 0; i < labels.length; i++) {
            int a = labels[i], t = truth[i];
            if (a >= 0) {
                either[a]++;
            }
            if (t >= 0 && t != a) {
                either[t]++;
            }
            if (a >= 0 && a == t) {
                both[a]++;
            }
        }
        double[] out = new double[parts];
        for (int p = 0; p < parts; p++) {
            out[p] = either[p] == 0 ? 1 : (double) both[p] / either[p];
        }
        return out;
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
