package org.posegen.testutil;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/** Rigs and pictures made by the tests themselves. */
public final class TestRigs {
    private TestRigs() {
    }

    /** A 19-bone biped on a 400 x 500 picture, arms spread, legs apart. */
    public static SkeletonData biped() {
        List<BoneSpec> b = new ArrayList<>();
        b.add(new BoneSpec("spine", null, 200, 260, 200, 140));
        b.add(new BoneSpec("neck", "spine", 200, 140, 200, 115));
        b.add(new BoneSpec("head", "neck", 200, 115, 200, 55));
        b.add(new BoneSpec("shoulder_l", "spine", 200, 140, 160, 145));
        b.add(new BoneSpec("upper_arm_l", "shoulder_l", 160, 145, 110, 150));
        b.add(new BoneSpec("lower_arm_l", "upper_arm_l", 110, 150, 60, 155));
        b.add(new BoneSpec("hand_l", "lower_arm_l", 60, 155, 35, 157));
        b.add(new BoneSpec("shoulder_r", "spine", 200, 140, 240, 145));
        b.add(new BoneSpec("upper_arm_r", "shoulder_r", 240, 145, 290, 150));
        b.add(new BoneSpec("lower_arm_r", "upper_arm_r", 290, 150, 340, 155));
        b.add(new BoneSpec("hand_r", "lower_arm_r", 340, 155, 365, 157));
        b.add(new BoneSpec("hip_l", "spine", 200, 260, 175, 275));
        b.add(new BoneSpec("upper_leg_l", "hip_l", 175, 275, 165, 360));
        b.add(new BoneSpec("lower_leg_l", "upper_leg_l", 165, 360, 160, 445));
        b.add(new BoneSpec("foot_l", "lower_leg_l", 160, 445, 135, 460));
        b.add(new BoneSpec("hip_r", "spine", 200, 260, 225, 275));
        b.add(new BoneSpec("upper_leg_r", "hip_r", 225, 275, 235, 360));
        b.add(new BoneSpec("lower_leg_r", "upper_leg_r", 235, 360, 240, 445));
        b.add(new BoneSpec("foot_r", "lower_leg_r", 240, 445, 265, 460));
        return SkeletonData.of("biped", b);
    }

    /**
     * A picture of the rig: every bone drawn as a thick round-capped stroke (thicker for the
     * spine and head), each bone in its own colour, transparent elsewhere.
     */
    public static BufferedImage pictureOf(SkeletonData rig, int width, int height) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        for (int i = 0; i < rig.boneCount(); i++) {
            BoneData d = rig.bone(i);
            float thick = d.name().equals("spine") ? 60 : d.name().equals("head") ? 50 : 18;
            g.setStroke(new BasicStroke(thick, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.setColor(Color.getHSBColor(i / (float) rig.boneCount(), 0.7f, 0.9f));
            g.draw(new Line2D.Double(d.startX(), d.startY(), d.endX(), d.endY()));
        }
        g.dispose();
        return img;
    }

    /** Alpha of pixel (x, y). */
    public static int alpha(BufferedImage img, int x, int y) {
        return img.getRGB(x, y) >>> 24;
    }
}
