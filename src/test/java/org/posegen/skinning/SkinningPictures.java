package org.posegen.skinning;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.List;

import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/** Pictures and rigs the skinning tests draw themselves. */
final class SkinningPictures {
    /** Two-legs picture: 200 x 300. */
    static final int LEGS_W = 200, LEGS_H = 300;
    /** The pelvis block spans x [66, 134), y [40, 100); the legs start below it. */
    static final int PELVIS_X0 = 66, PELVIS_X1 = 134, PELVIS_Y0 = 40, CROTCH_Y = 100;
    /** Left leg x [70, 98), right leg x [102, 130): 28 px wide, 4 px apart; both end at y 260. */
    static final int LEFT_X0 = 70, LEFT_X1 = 98, RIGHT_X0 = 102, RIGHT_X1 = 130, LEG_END_Y = 260;
    static final int LEG_WIDTH = LEFT_X1 - LEFT_X0;

    /** Straight-arm picture: 300 x 200, a 30 px thick horizontal arm from x 30 to 250 around y 100. */
    static final int ARM_W = 300, ARM_H = 200, ARM_THICKNESS = 30;
    static final double ELBOW_X = 140, ELBOW_Y = 100;

    private SkinningPictures() {
    }

    /**
     * Two vertical opaque bars (the legs) 4 px apart, joined at the top by a pelvis block;
     * transparent elsewhere. No anti-aliasing, so the gap is exactly 4 transparent columns.
     */
    static BufferedImage twoLegs() {
        BufferedImage img = new BufferedImage(LEGS_W, LEGS_H, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setColor(new Color(40, 60, 200));
        g.fillRect(PELVIS_X0, PELVIS_Y0, PELVIS_X1 - PELVIS_X0, CROTCH_Y - PELVIS_Y0);
        g.setColor(new Color(200, 60, 40));
        g.fillRect(LEFT_X0, CROTCH_Y, LEG_WIDTH, LEG_END_Y - CROTCH_Y);
        g.setColor(new Color(40, 180, 60));
        g.fillRect(RIGHT_X0, CROTCH_Y, RIGHT_X1 - RIGHT_X0, LEG_END_Y - CROTCH_Y);
        g.dispose();
        return img;
    }

    /** Spine in the pelvis block, hips to the top of each leg, then upper and lower leg down each leg's middle. */
    static SkeletonData twoLegsRig() {
        double lx = (LEFT_X0 + LEFT_X1) / 2.0, rx = (RIGHT_X0 + RIGHT_X1) / 2.0;
        return SkeletonData.of("legs", List.of(
                new BoneSpec("spine", null, 100, 90, 100, 50),
                new BoneSpec("hip_l", "spine", 100, 90, lx, 105),
                new BoneSpec("upper_leg_l", "hip_l", lx, 105, lx, 180),
                new BoneSpec("lower_leg_l", "upper_leg_l", lx, 180, lx, 250),
                new BoneSpec("hip_r", "spine", 100, 90, rx, 105),
                new BoneSpec("upper_leg_r", "hip_r", rx, 105, rx, 180),
                new BoneSpec("lower_leg_r", "upper_leg_r", rx, 180, rx, 250)));
    }

    /** True when picture pixel (x, y) lies in the right leg at least one leg width below the crotch. */
    static boolean inRightLegBelowJoint(double x, double y) {
        return x >= RIGHT_X0 && x < RIGHT_X1 && y >= CROTCH_Y + LEG_WIDTH && y < LEG_END_Y;
    }

    /** True when picture pixel (x, y) lies anywhere in the right leg. */
    static boolean inRightLeg(double x, double y) {
        return x >= RIGHT_X0 && x < RIGHT_X1 && y >= CROTCH_Y && y < LEG_END_Y;
    }

    /**
     * A straight horizontal arm, {@value #ARM_THICKNESS} px thick, striped across
     * every 10 px so bending shows, with a dark outline.
     */
    static BufferedImage straightArm() {
        BufferedImage img = new BufferedImage(ARM_W, ARM_H, BufferedImage.TYPE_INT_ARGB);
        int top = (int) ELBOW_Y - ARM_THICKNESS / 2;
        for (int y = top; y < top + ARM_THICKNESS; y++) {
            for (int x = 30; x < 250; x++) {
                boolean edge = y < top + 2 || y >= top + ARM_THICKNESS - 2 || x < 32 || x >= 248;
                int c = edge ? 0xFF202020 : ((x / 10) % 2 == 0 ? 0xFFF0C090 : 0xFFC05030);
                img.setRGB(x, y, c);
            }
        }
        return img;
    }

    /** Upper arm from the shoulder (40, 100) to the elbow (140, 100), lower arm on to (240, 100). */
    static SkeletonData armRig() {
        return SkeletonData.of("arm", List.of(
                new BoneSpec("upper_arm", null, 40, ELBOW_Y, ELBOW_X, ELBOW_Y),
                new BoneSpec("lower_arm", "upper_arm", ELBOW_X, ELBOW_Y, 240, ELBOW_Y)));
    }
}
