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
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/**
 * A flat figure (filled shapes, no outlines, anti-aliased, in the style of flat vector clip art)
 * whose sleeves have the shirt's colour and touch it (no gap between arm and body): nothing but the
 * silhouette tells a sleeve from the chest. The shirt is a trapezoid whose top runs from the neck
 * down to its corners {@code slope} pixels lower; {@code shirtHalf} is its half width at the top,
 * {@code neckHalf} the neck's half width. Each arm is a round-capped stroke from the shoulder (just
 * inside the shirt's corner) to the elbow over the shirt's side, a bare forearm and a round hand.
 * With {@code across}, the picture's left arm is a whole sleeve of the shirt's colour whose forearm
 * crosses the chest to a hand on it, and the right arm, also a whole sleeve, hangs beside the
 * torso. The rig is placed by hand at the drawn joints. Ground truth: each arm's shape (sleeve,
 * forearm, hand, the sleeve's round top included), the right forearm with its hand, and the torso:
 * the shirt but the arms and the neck's round end over it. Lengths in pixels.
 */
final class FlatSleeveFigure {
    final BufferedImage picture;
    final SkeletonData rig;
    /** True where the picture's right arm is (sleeve, forearm, hand). */
    final boolean[] armR;
    /** True where either arm (or the neck, also drawn over the shirt) is. */
    final boolean[] arms;
    /** True where the right forearm with its hand is. */
    final boolean[] forearmR;
    /** True where the torso shows: the shirt but the arms over it. */
    final boolean[] torso;
    /** True where the shirt lies under the right arm (what the raised arm uncovers). */
    final boolean[] underArmR;
    final int width, height, shirt, skin;
    /** True for the figure with the picture's left arm across the chest. */
    final boolean across;
    final String name;

    private FlatSleeveFigure(String name, boolean across, BufferedImage picture, SkeletonData rig, boolean[] armR, boolean[] arms, boolean[] forearmR,
                             boolean[] torso, boolean[] underArmR, int shirt, int skin) {
        this.name = name;
        this.picture = picture;
        this.rig = rig;
        this.armR = armR;
        this.arms = arms;
        this.forearmR = forearmR;
        this.torso = torso;
        this.underArmR = underArmR;
        this.width = picture.getWidth();
        this.height = picture.getHeight();
        this.shirt = shirt;
        this.skin = skin;
        this.across = across;
    }

    @Override
    public String toString() {
        return name;
    }

    static FlatSleeveFigure draw(double shirtHalf, double neckHalf, double slope, boolean across) {
        int w = 300, h = 440;
        double cx = 150, top = 92, bottom = 215;
        Color shirt = across ? new Color(46, 134, 193) : new Color(192, 57, 43), skin = new Color(241, 194, 125);
        Color trousers = new Color(52, 73, 94), hair = new Color(59, 42, 26);
        List<BoneSpec> bones = new ArrayList<>();
        bones.add(HangingArmFigure.bone("spine", null, cx, bottom, cx, top + 5));
        bones.add(HangingArmFigure.bone("neck", "spine", cx, top + 5, cx, top - 17));
        bones.add(HangingArmFigure.bone("head", "neck", cx, top - 17, cx, top - 72));
        Path2D.Double body = new Path2D.Double();
        body.moveTo(cx - shirtHalf, top + slope);
        body.lineTo(cx - neckHalf - 4, top);
        body.lineTo(cx + neckHalf + 4, top);
        body.lineTo(cx + shirtHalf, top + slope);
        body.lineTo(cx + shirtHalf + 4, bottom);
        body.lineTo(cx - shirtHalf - 4, bottom);
        body.closePath();
        Area[] sleeve = new Area[2], fore = new Area[2], hand = new Area[2];
        for (int s = 0; s < 2; s++) {
            String k = s == 0 ? "l" : "r";
            double m = s == 0 ? -1 : 1;
            double sx = cx + m * (shirtHalf - 3), sy = top + slope + 8;
            double ex, ey, wx, wy, tx, ty;
            boolean crossing = across && s == 0;
            if (crossing) {
                ex = cx + m * (shirtHalf + 5);
                ey = sy + 50;
                wx = cx + 0.6 * shirtHalf;
                wy = sy + 36;
            } else {
                ex = cx + m * (shirtHalf + 6);
                ey = sy + 55;
                wx = cx + m * (shirtHalf + 9);
                wy = ey + 55;
            }
            double dx = wx - ex, dy = wy - ey, len = Math.hypot(dx, dy);
            double r = 8.5;
            tx = wx + dx / len * 2 * r;
            ty = wy + dy / len * 2 * r;
            double upperWidth = across ? 15 : 17, foreWidth = across ? 14 : 13;
            sleeve[s] = stroke(upperWidth, sx, sy, ex, ey);
            fore[s] = stroke(foreWidth, ex, ey, wx, wy);
            hand[s] = new Area(new Ellipse2D.Double(wx + dx / len * r - r, wy + dy / len * r - r, 2 * r, 2 * r));
            bones.add(HangingArmFigure.bone("shoulder_" + k, "spine", cx, top + 5, sx, sy));
            bones.add(HangingArmFigure.bone("upper_arm_" + k, "shoulder_" + k, sx, sy, ex, ey));
            bones.add(HangingArmFigure.bone("lower_arm_" + k, "upper_arm_" + k, ex, ey, wx, wy));
            bones.add(HangingArmFigure.bone("hand_" + k, "lower_arm_" + k, wx, wy, tx, ty));
        }
        Area legs = new Area();
        for (int s = 0; s < 2; s++) {
            String k = s == 0 ? "l" : "r";
            double m = s == 0 ? -1 : 1;
            double hx = cx + m * 10, kx = cx + m * 13, ax = cx + m * 15;
            legs.add(stroke(22, hx, bottom - 5, kx, 312));
            legs.add(stroke(22, kx, 312, ax, 410));
            legs.add(new Area(new Ellipse2D.Double(ax + m * 5 - 17, 403, 34, 14)));
            bones.add(HangingArmFigure.bone("hip_" + k, "spine", cx, bottom, hx, bottom + 5));
            bones.add(HangingArmFigure.bone("upper_leg_" + k, "hip_" + k, hx, bottom + 5, kx, 312));
            bones.add(HangingArmFigure.bone("lower_leg_" + k, "upper_leg_" + k, kx, 312, ax, 405));
            bones.add(HangingArmFigure.bone("foot_" + k, "lower_leg_" + k, ax, 405, ax + m * 18, 412));
        }
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        fill(g, legs, trousers);
        fill(g, body, shirt);
        for (int s = 1; s >= 0; s--) { // the picture's left arm last: the crossing one lies over everything
            fill(g, sleeve[s], shirt);
            fill(g, fore[s], across ? shirt : skin);
            fill(g, hand[s], skin);
        }
        Area neck = stroke(2 * neckHalf, cx, top - 30, cx, top + 11);
        fill(g, neck, skin);
        fill(g, new Area(new Ellipse2D.Double(cx - 27, top - 82, 54, 56)), skin);
        fill(g, new Area(new Ellipse2D.Double(cx - 28, top - 88, 56, 26)), hair);
        g.dispose();
        Area right = new Area(sleeve[1]);
        right.add(fore[1]);
        right.add(hand[1]);
        Area both = new Area(right);
        both.add(neck); // drawn over the shirt too: not the torso's

        both.add(sleeve[0]);
        both.add(fore[0]);
        both.add(hand[0]);
        Area forearm = new Area(fore[1]);
        forearm.add(hand[1]);
        boolean[] armR = HangingArmFigure.mask(right, w, h), arms = HangingArmFigure.mask(both, w, h);
        boolean[] torso = HangingArmFigure.mask(body, w, h), under = torso.clone();
        for (int i = 0; i < torso.length; i++) {
            torso[i] &= !arms[i];
            under[i] &= armR[i];
        }
        String name = (across ? "arm across, " : "") + "shirt " + (int) (2 * shirtHalf) + ", neck " + (int) (2 * neckHalf)
                + ", slope " + (int) slope;
        return new FlatSleeveFigure(name, across, img, SkeletonData.of("flat-sleeves", HangingArmFigure.ordered(bones)), armR, arms,
                HangingArmFigure.mask(forearm, w, h), torso, under, shirt.getRGB(), skin.getRGB());
    }

    private static Area stroke(double width, double x0, double y0, double x1, double y1) {
        return new Area(new BasicStroke((float) width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND)
                .createStrokedShape(new Line2D.Double(x0, y0, x1, y1)));
    }

    private static void fill(Graphics2D g, Shape s, Color c) {
        g.setColor(c);
        g.fill(s);
    }
}
