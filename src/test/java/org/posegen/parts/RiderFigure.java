package org.posegen.parts;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/**
 * Synthetic clip-art figures (outlined shapes, anti-aliased, in the style of {@link HangingArmFigure})
 * where something drawn over or next to an arm is not the arm: {@link Kind#HAIR} long hair falling in
 * front of both shoulders to the chest, over the sleeves; {@link Kind#BAG} a bag on the right hip hanging
 * from a strap across the chest from the left shoulder, the right hand resting on it; {@link Kind#BEHIND}
 * the hands behind the back (upper arms drawn behind the torso's sides, the forearms hidden behind it).
 * {@code sameColour} draws the sleeves in the shirt's colour (only the outline tells them apart). Ground
 * truth: the visible right arm (outline included) and the pixels of the thing that is not the arm (the
 * hair's fill, the bag's fill; none for BEHIND).
 */
final class RiderFigure {
    enum Kind { HAIR, BAG, BEHIND }

    final BufferedImage picture;
    final SkeletonData rig;
    /**
     * True where the picture shows the right arm (its outline included); for {@link Kind#BEHIND} the
     * whole right upper arm to the elbow, also where the torso hides it (what may rise with it).
     */
    final boolean[] armR;
    /** True on the fill of what rides on the arm (the hair, the bag), its outline left out. */
    final boolean[] rider;
    final int width, height;

    private RiderFigure(BufferedImage picture, SkeletonData rig, boolean[] armR, boolean[] rider) {
        this.picture = picture;
        this.rig = rig;
        this.armR = armR;
        this.rider = rider;
        this.width = picture.getWidth();
        this.height = picture.getHeight();
    }

    static RiderFigure draw(Kind kind, boolean sameColour) {
        int w = 300, h = 420;
        double cx = 150, tw = 88, tx0 = cx - tw / 2, tx1 = cx + tw / 2, ty0 = 100, ty1 = 244;
        double armW = 26, sy = ty0 + 12;
        Color shirt = new Color(170, 120, 200), sleeve = sameColour ? shirt : new Color(70, 150, 90);
        Color skin = new Color(244, 200, 160), jeans = new Color(50, 70, 100), ink = new Color(35, 28, 40);
        Color brown = new Color(112, 48, 14);
        Shape torso = new RoundRectangle2D.Double(tx0, ty0, tw, ty1 - ty0, 22, 22);
        Shape head = new Ellipse2D.Double(cx - 30, 26, 60, 64);
        Shape neck = new Rectangle2D.Double(cx - 10, 84, 20, 22);
        Shape legL = new RoundRectangle2D.Double(cx - 36, ty1 - 12, 32, 150, 10, 10);
        Shape legR = new RoundRectangle2D.Double(cx + 4, ty1 - 12, 32, 150, 10, 10);
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        double[][] joints = new double[2][];
        Shape[] arms = new Shape[2];
        for (int s = 0; s < 2; s++) {
            double m = s == 0 ? -1 : 1;
            double shX = cx + m * (tw / 2 - 8);
            if (kind == Kind.BEHIND) {
                double elX = cx + m * (tw / 2 + 12), elY = ty0 + 92, wrX = cx + m * (tw / 2 - 26), wrY = ty0 + 138;
                arms[s] = stroked(new double[]{shX, sy, elX, elY, wrX, wrY}, armW);
                joints[s] = new double[]{shX, sy, elX, elY, wrX, wrY, wrX - m * 14, wrY + 8};
            } else {
                double x = cx + m * (tw / 2 - 10 + armW / 2), wrY = kind == Kind.BAG && s == 1 ? ty0 + 108 : ty0 + 118;
                double elX = x + m * 4, wrX = x + m * (kind == Kind.BAG && s == 1 ? 2 : 6);
                Area a = new Area(stroked(new double[]{shX + m * 4, sy, elX, sy + 56, wrX, wrY}, armW));
                a.add(new Area(new Ellipse2D.Double(wrX - 15, wrY, 30, 32)));
                arms[s] = a;
                joints[s] = new double[]{shX + m * 4, sy, elX, sy + 56, wrX, wrY, wrX, wrY + 30};
            }
        }
        Area bagShape = new Area(new RoundRectangle2D.Double(tx1 - 34, ty0 + 118, 74, 58, 8, 8));
        Shape strap = stroked(new double[]{tx0 + 14, ty0 + 4, tx1 - 8, ty0 + 122}, 9);
        if (kind == Kind.BEHIND) {
            HangingArmFigure.fill(g, arms[0], sleeve, ink);
            HangingArmFigure.fill(g, arms[1], sleeve, ink);
        }
        HangingArmFigure.fill(g, legL, jeans, ink);
        HangingArmFigure.fill(g, legR, jeans, ink);
        HangingArmFigure.fill(g, neck, skin, ink);
        HangingArmFigure.fill(g, torso, shirt, ink);
        if (kind == Kind.BAG) {
            HangingArmFigure.fill(g, strap, brown, ink);
            HangingArmFigure.fill(g, bagShape, new Color(160, 70, 20), ink);
        }
        if (kind != Kind.BEHIND) {
            for (int s = 0; s < 2; s++) {
                HangingArmFigure.fill(g, arms[s], sleeve, ink);
                double[] j = joints[s];
                HangingArmFigure.fill(g, new Ellipse2D.Double(j[4] - 15, j[5], 30, 32), skin, ink);
            }
        }
        Path2D.Double hair = new Path2D.Double();
        hair.moveTo(cx - 34, 30);
        hair.lineTo(cx + 34, 30);
        hair.lineTo(cx + 56, 196);
        hair.lineTo(cx + 24, 202);
        hair.lineTo(cx + 20, 96);
        hair.lineTo(cx - 20, 96);
        hair.lineTo(cx - 24, 202);
        hair.lineTo(cx - 56, 196);
        hair.closePath();
        if (kind == Kind.HAIR) {
            HangingArmFigure.fill(g, hair, brown, ink);
        }
        HangingArmFigure.fill(g, head, skin, ink);
        g.dispose();

        Area arm = new Area(arms[1]);
        Area visible;
        if (kind == Kind.BEHIND) {
            visible = withOutline(new Area(stroked(Arrays.copyOf(joints[1], 4), armW))); // the whole upper arm, to the elbow
        } else {
            arm.add(new Area(new Ellipse2D.Double(joints[1][4] - 15, joints[1][5], 30, 32)));
            visible = withOutline(arm);
            Area front = kind == Kind.HAIR ? new Area(hair) : new Area();
            front.add(new Area(head));
            visible.subtract(withOutline(front));
        }
        Area rider = new Area();
        if (kind == Kind.HAIR) {
            rider = new Area(hair);
            rider.subtract(withOutline(new Area(head)));
        } else if (kind == Kind.BAG) {
            rider = bagShape;
            rider.subtract(withOutline(arm));
        }
        rider.subtract(new Area(new BasicStroke(5f).createStrokedShape(rider)));
        return new RiderFigure(img, rig(cx, ty0, ty1, joints, kind == Kind.BEHIND ? 0 : 3),
                HangingArmFigure.mask(visible, w, h), HangingArmFigure.mask(rider, w, h));
    }

    /** {@link #biped} over {@code arm} with the hips at ty1 - 10, its arm bones drawn at {@code armOrder}. */
    private static SkeletonData rig(double cx, double ty0, double ty1, double[][] arm, int armOrder) {
        SkeletonData rig = biped("riders", cx, ty1 - 10, ty0, arm, 20, new double[]{ty1 + 2, ty1 + 70, ty1 + 132, ty1 + 136});
        return rig.withBones(rig.bones().stream()
                .map(b -> b.name().contains("arm") || b.name().contains("hand") ? b.withOrder(armOrder) : b).toList());
    }

    /**
     * A biped rig with {@link HangingArmFigure#ordered} draw orders: spine from (cx, hipY) up to (cx, ty0 + 6),
     * neck to (cx, 84), head to (cx, 34); per side shoulder, elbow, wrist and hand tip from {@code arm[s]}
     * ({x, y} four times; the picture's left arm first); per side a hip bone from (cx, hipY) to
     * (cx -+ legX, legY[0]), then knee, ankle and toe at legY[1..3].
     */
    static SkeletonData biped(String name, double cx, double hipY, double ty0, double[][] arm, double legX, double[] legY) {
        List<BoneSpec> b = new ArrayList<>();
        b.add(HangingArmFigure.bone("spine", null, cx, hipY, cx, ty0 + 6));
        b.add(HangingArmFigure.bone("neck", "spine", cx, ty0 + 6, cx, 84));
        b.add(HangingArmFigure.bone("head", "neck", cx, 84, cx, 34));
        String[] side = {"l", "r"};
        for (int s = 0; s < 2; s++) {
            String k = side[s];
            double[] a = arm[s];
            b.add(HangingArmFigure.bone("shoulder_" + k, "spine", cx, ty0 + 6, a[0], a[1]));
            b.add(HangingArmFigure.bone("upper_arm_" + k, "shoulder_" + k, a[0], a[1], a[2], a[3]));
            b.add(HangingArmFigure.bone("lower_arm_" + k, "upper_arm_" + k, a[2], a[3], a[4], a[5]));
            b.add(HangingArmFigure.bone("hand_" + k, "lower_arm_" + k, a[4], a[5], a[6], a[7]));
        }
        for (int s = 0; s < 2; s++) {
            String k = side[s];
            double lx = s == 0 ? cx - legX : cx + legX;
            b.add(HangingArmFigure.bone("hip_" + k, "spine", cx, hipY, lx, legY[0]));
            b.add(HangingArmFigure.bone("upper_leg_" + k, "hip_" + k, lx, legY[0], lx, legY[1]));
            b.add(HangingArmFigure.bone("lower_leg_" + k, "upper_leg_" + k, lx, legY[1], lx, legY[2]));
            b.add(HangingArmFigure.bone("foot_" + k, "lower_leg_" + k, lx, legY[2], lx, legY[3]));
        }
        return SkeletonData.of(name, HangingArmFigure.ordered(b));
    }

    private static Area withOutline(Area a) {
        Area out = new Area(new BasicStroke(3f).createStrokedShape(a));
        out.add(a);
        return out;
    }

    /** A polyline through {x0, y0, x1, y1, ...} stroked {@code width} wide with round caps and joins. */
    private static Shape stroked(double[] xy, double width) {
        Path2D.Double p = new Path2D.Double();
        p.moveTo(xy[0], xy[1]);
        for (int k = 2; k < xy.length; k += 2) {
            p.lineTo(xy[k], xy[k + 1]);
        }
        return new Area(new BasicStroke((float) width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND).createStrokedShape(p));
    }
}
