package org.posegen.parts;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;

import org.posegen.skeleton.SkeletonData;

/**
 * A synthetic clip-art figure with its hands on its hips (outlined shapes, anti-aliased, in the
 * style of {@link HangingArmFigure}): short green sleeves, bare forearms bent back in from the elbow,
 * each hand laid over the top of the trousers, which are one colour from the waist down to the
 * feet. Its rig is inexact the way a fitted rig is: each hand bone runs {@code overshoot} pixels
 * past the drawn hand onto the trousers. Ground truth: the right arm's shape (sleeve, forearm and
 * hand with their outlines) and the trousers' visible pixels.
 */
final class HandsOnHipsFigure {
    final BufferedImage picture;
    final SkeletonData rig;
    /** True where the picture's right arm (upper arm, forearm, hand, outline included) is. */
    final boolean[] armR;
    /** True where the trousers show (not under a hand). */
    final boolean[] trousers;
    final int width, height;
    /** The right shoulder joint. */
    final double shoulderX, shoulderY;

    private HandsOnHipsFigure(BufferedImage picture, SkeletonData rig, boolean[] armR, boolean[] trousers, double sx, double sy) {
        this.picture = picture;
        this.rig = rig;
        this.armR = armR;
        this.trousers = trousers;
        this.width = picture.getWidth();
        this.height = picture.getHeight();
        this.shoulderX = sx;
        this.shoulderY = sy;
    }

    static HandsOnHipsFigure draw(double overshoot) {
        int w = 300, h = 400;
        double cx = 150, tw = 84, tx0 = cx - tw / 2, tx1 = cx + tw / 2, ty0 = 96, ty1 = 226;
        double armW = 22, sy = ty0 + 12;
        Color shirt = new Color(120, 200, 235), sleeve = new Color(64, 140, 84), skin = new Color(244, 200, 160);
        Color jeans = new Color(30, 40, 140), ink = new Color(40, 30, 35);
        Shape torso = new RoundRectangle2D.Double(tx0, ty0, tw, ty1 - ty0 + 12, 24, 24);
        Shape head = new Ellipse2D.Double(cx - 30, 22, 60, 64);
        Shape neck = new java.awt.geom.Rectangle2D.Double(cx - 10, 80, 20, 22);
        Path2D.Double legs = new Path2D.Double();
        legs.moveTo(tx0 + 2, ty1);
        legs.lineTo(tx1 - 2, ty1);
        legs.lineTo(tx1 + 2, 380);
        legs.lineTo(cx + 6, 380);
        legs.lineTo(cx, 290);
        legs.lineTo(cx - 6, 380);
        legs.lineTo(tx0 - 2, 380);
        legs.closePath();
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        HangingArmFigure.fill(g, neck, skin, ink);
        HangingArmFigure.fill(g, torso, shirt, ink);
        HangingArmFigure.fill(g, legs, jeans, ink);
        HangingArmFigure.fill(g, head, skin, ink);
        double[][] joints = new double[2][];
        Area armRight = null;
        Area handsArea = new Area();
        for (int s = 0; s < 2; s++) {
            double m = s == 0 ? -1 : 1; // the picture's left arm on the left
            double shX = cx + m * (tw / 2 - 8), elX = cx + m * (tw / 2 + 30), elY = 170;
            double wrX = cx + m * (tw / 2 - 2), wrY = ty1 + 4;
            double haX = wrX - m * 10, haY = wrY + 18; // the hand's centre, over the trousers' top
            Shape upper = stroked(shX, sy, elX, elY, armW + 6);
            Shape fore = stroked(elX, elY, wrX, wrY, armW);
            Shape hand = new Ellipse2D.Double(haX - 16, haY - 18, 32, 36);
            HangingArmFigure.fill(g, hand, skin, ink);
            HangingArmFigure.fill(g, fore, skin, ink);
            HangingArmFigure.fill(g, upper, sleeve, ink);
            double dx = haX - wrX, dy = haY - wrY, d = Math.hypot(dx, dy);
            double reach = d + 17 + overshoot; // the hand ends about 17 px past its centre
            joints[s] = new double[]{shX, sy, elX, elY, wrX, wrY, wrX + dx / d * reach, wrY + dy / d * reach};
            handsArea.add(new Area(hand));
            if (s == 1) {
                armRight = new Area(upper);
                armRight.add(new Area(fore));
                armRight.add(new Area(hand));
            }
        }
        g.dispose();
        Area withOutline = new Area(new BasicStroke(3f).createStrokedShape(armRight));
        withOutline.add(armRight);
        boolean[] arm = HangingArmFigure.mask(withOutline, w, h);
        Area handsWithOutline = new Area(new BasicStroke(3f).createStrokedShape(handsArea));
        handsWithOutline.add(handsArea);
        boolean[] underHands = HangingArmFigure.mask(handsWithOutline, w, h), trouserMask = HangingArmFigure.mask(legs, w, h);
        for (int i = 0; i < trouserMask.length; i++) {
            trouserMask[i] &= !underHands[i] && !arm[i];
        }
        return new HandsOnHipsFigure(img, rig(cx, ty0, ty1, joints), arm, trouserMask, joints[1][0], joints[1][1]);
    }

    /** A biped rig ({@link RiderFigure#biped}) with the hips low in the trousers (at ty1 + 20, as the fit places them). */
    private static SkeletonData rig(double cx, double ty0, double ty1, double[][] arm) {
        return RiderFigure.biped("hands-on-hips", cx, ty1 + 20, ty0, arm, 22, new double[]{ty1 + 40, ty1 + 95, ty1 + 146, ty1 + 152});
    }

    private static Shape stroked(double x0, double y0, double x1, double y1, double width) {
        return new Area(new BasicStroke((float) width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND)
                .createStrokedShape(new java.awt.geom.Line2D.Double(x0, y0, x1, y1)));
    }
}
