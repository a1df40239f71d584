package org.posegen.parts;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/**
 * A synthetic clip-art figure in a short-sleeved shirt (outlined shapes, anti-aliased, in the style
 * of {@link HangingArmFigure}) whose sleeves have the shirt's colour: only a drawn seam sets each
 * apart from the chest, running from the armpit {@code seam} of the way up to the shoulder's top
 * (1: all the way; less: the rest of the way no line, as on the police officer), with a badge on the
 * chest beside the right seam and a collar drawn at the neck. The bare forearms hang over the
 * torso's sides, the hands by the hips. Its rig is off the way the automatic fit's can be: the
 * shoulder joints lie on one flat line with the spine's top, {@code drop} pixels below the true
 * shoulders, and the neck runs from there up to the chin. Ground truth: the torso's visible pixels
 * (the shirt but the sleeves, outline included) and the right arm (sleeve, forearm and hand with their
 * outlines).
 */
final class FlatShoulderFigure {
    final BufferedImage picture;
    final SkeletonData rig;
    /** True where the picture's right arm (sleeve, forearm, hand, outline included) is. */
    final boolean[] armR;
    /** True where the right sleeve (with its outline) is. */
    final boolean[] sleeveR;
    /** True where the torso shows: the shirt but the sleeves and the forearms over it. */
    final boolean[] torso;
    final int width, height;
    /** The rig's right shoulder joint. */
    final double shoulderX, shoulderY;

    private FlatShoulderFigure(BufferedImage picture, SkeletonData rig, boolean[] armR, boolean[] sleeveR, boolean[] torso,
                               double sx, double sy) {
        this.picture = picture;
        this.rig = rig;
        this.armR = armR;
        this.sleeveR = sleeveR;
        this.torso = torso;
        this.width = picture.getWidth();
        this.height = picture.getHeight();
        this.shoulderX = sx;
        this.shoulderY = sy;
    }

    static FlatShoulderFigure draw(double seam, double drop) {
        int w = 300, h = 420;
        double cx = 150, top = 100, waist = 250;
        Color shirt = new Color(90, 200, 240), skin = new Color(244, 200, 160), badge = new Color(200, 190, 30);
        Color trousers = new Color(20, 30, 130), ink = new Color(30, 30, 35);
        Shape body = new RoundRectangle2D.Double(cx - 46, top, 92, waist - top, 28, 28);
        Shape head = new Ellipse2D.Double(cx - 30, 20, 60, 64);
        Shape neck = new Rectangle2D.Double(cx - 11, 76, 22, 30);
        Path2D.Double legs = new Path2D.Double();
        legs.moveTo(cx - 44, waist - 10);
        legs.lineTo(cx + 44, waist - 10);
        legs.lineTo(cx + 42, 400);
        legs.lineTo(cx + 6, 400);
        legs.lineTo(cx, 300);
        legs.lineTo(cx - 6, 400);
        legs.lineTo(cx - 42, 400);
        legs.closePath();
        Shape[] sleeves = new Shape[2], forearms = new Shape[2], hands = new Shape[2];
        double[][] seams = new double[2][];
        for (int s = 0; s < 2; s++) {
            double m = s == 0 ? -1 : 1; // the picture's left arm on the left
            Path2D.Double sl = new Path2D.Double();
            sl.moveTo(cx + m * 30, top + 1);       // the sleeve's inner top, on the shoulder
            sl.lineTo(cx + m * 50, top + 6);
            sl.lineTo(cx + m * 62, top + 22);
            sl.lineTo(cx + m * 66, top + 72);     // the hem's outer end
            sl.lineTo(cx + m * 38, top + 74);     // the armpit, over the torso's side
            sl.closePath();
            sleeves[s] = sl;
            seams[s] = new double[]{cx + m * 38, top + 74, cx + m * 30, top + 1};
            forearms[s] = new Area(new BasicStroke(20f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND)
                    .createStrokedShape(new Line2D.Double(cx + m * 52, top + 73, cx + m * 50, waist - 12)));
            hands[s] = new Ellipse2D.Double(cx + m * 50 - 13, waist - 22, 26, 32);
        }
        Area shirtArea = new Area(body);
        shirtArea.add(new Area(sleeves[0]));
        shirtArea.add(new Area(sleeves[1]));
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        HangingArmFigure.fill(g, legs, trousers, ink);
        HangingArmFigure.fill(g, neck, skin, ink);
        HangingArmFigure.fill(g, shirtArea, shirt, ink);
        HangingArmFigure.fill(g, head, skin, ink);
        for (int s = 0; s < 2; s++) {
            HangingArmFigure.fill(g, hands[s], skin, ink);
            HangingArmFigure.fill(g, forearms[s], skin, ink);
        }
        g.setColor(ink);
        g.draw(new Line2D.Double(cx - 13, top + 1, cx, top + 22)); // the collar
        g.draw(new Line2D.Double(cx + 13, top + 1, cx, top + 22));
        g.draw(new Line2D.Double(cx, top + 22, cx, waist - 12));     // the button placket
        for (int s = 0; s < 2; s++) {
            double[] l = seams[s];
            g.draw(new Line2D.Double(l[0], l[1], l[0] + seam * (l[2] - l[0]), l[1] + seam * (l[3] - l[1])));
            double m = s == 0 ? -1 : 1;
            g.draw(new Line2D.Double(cx + m * 38, top + 74, cx + m * 66, top + 72)); // the hem over the torso
        }
        Path2D.Double b = new Path2D.Double(); // the badge beside the right seam
        b.moveTo(cx + 14, top + 16);
        b.lineTo(cx + 28, top + 16);
        b.lineTo(cx + 28, top + 30);
        b.lineTo(cx + 21, top + 36);
        b.lineTo(cx + 14, top + 30);
        b.closePath();
        HangingArmFigure.fill(g, b, badge, ink);
        g.dispose();
        Area arm = new Area(sleeves[1]);
        arm.add(new Area(forearms[1]));
        arm.add(new Area(hands[1]));
        boolean[] armMask = HangingArmFigure.mask(outlined(arm), w, h), sleeveMask = HangingArmFigure.mask(outlined(new Area(sleeves[1])), w, h);
        Area covering = new Area(sleeves[0]);
        covering.add(new Area(sleeves[1]));
        for (int s = 0; s < 2; s++) {
            covering.add(new Area(forearms[s]));
            covering.add(new Area(hands[s]));
        }
        boolean[] torsoMask = HangingArmFigure.mask(body, w, h), covered = HangingArmFigure.mask(outlined(covering), w, h);
        for (int i = 0; i < torsoMask.length; i++) {
            torsoMask[i] &= !covered[i];
        }
        double sy = top + 12 + drop, sx = cx + 44;
        return new FlatShoulderFigure(img, rig(cx, sy, sx - cx, waist), armMask, sleeveMask, torsoMask, sx, sy);
    }

    /** The fit-like rig: spine from the hips up to the flat shoulder line at {@code sy}, shoulders along it, neck up to the chin. */
    private static SkeletonData rig(double cx, double sy, double half, double waist) {
        List<BoneSpec> b = new ArrayList<>();
        b.add(HangingArmFigure.bone("spine", null, cx, waist + 16, cx, sy));
        b.add(HangingArmFigure.bone("neck", "spine", cx, sy, cx, 84));
        b.add(HangingArmFigure.bone("head", "neck", cx, 84, cx, 26));
        String[] side = {"l", "r"};
        for (int s = 0; s < 2; s++) {
            String k = side[s];
            double m = s == 0 ? -1 : 1;
            b.add(HangingArmFigure.bone("shoulder_" + k, "spine", cx, sy, cx + m * half, sy));
            b.add(HangingArmFigure.bone("upper_arm_" + k, "shoulder_" + k, cx + m * half, sy, cx + m * 52, 170));
            b.add(HangingArmFigure.bone("lower_arm_" + k, "upper_arm_" + k, cx + m * 52, 170, cx + m * 50, waist - 14));
            b.add(HangingArmFigure.bone("hand_" + k, "lower_arm_" + k, cx + m * 50, waist - 14, cx + m * 50, waist + 6));
        }
        for (int s = 0; s < 2; s++) {
            String k = side[s];
            double lx = s == 0 ? cx - 22 : cx + 22;
            b.add(HangingArmFigure.bone("hip_" + k, "spine", cx, waist + 16, lx, waist + 30));
            b.add(HangingArmFigure.bone("upper_leg_" + k, "hip_" + k, lx, waist + 30, lx, waist + 90));
            b.add(HangingArmFigure.bone("lower_leg_" + k, "upper_leg_" + k, lx, waist + 90, lx, 385));
            b.add(HangingArmFigure.bone("foot_" + k, "lower_leg_" + k, lx, 385, lx, 398));
        }
        return SkeletonData.of("flat-shoulders", HangingArmFigure.ordered(b));
    }

    private static Area outlined(Area a) {
        Area out = new Area(new BasicStroke(3f).createStrokedShape(a));
        out.add(a);
        return out;
    }

}
