package org.posegen.parts;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;

/**
 * A synthetic clip-art figure whose arms hang along the torso, drawn over its sides (outlined
 * shapes, anti-aliased), with its fitted biped rig and the ground truth the picture hides: the
 * torso's full shape (also under the arms) and each arm's shape. {@code variant} changes the
 * proportions and colours: 0 green sleeves on a red shirt, 1 sleeves of the shirt's colour (only
 * the outline tells them apart), 2 a wider figure with striped shirt and arms further inside, 3 the
 * same with a checked shirt (10 px squares, so what the arm hides continues a pattern in both directions).
 */
final class HangingArmFigure {
    final BufferedImage picture;
    final SkeletonData rig;
    /** True where the torso is, also under the arms. */
    final boolean[] torso;
    /** True where the picture's right arm (upper arm, forearm, hand) is. */
    final boolean[] armR;
    final int width, height;
    /** The shoulder joint of the right arm. */
    final double shoulderX, shoulderY;
    final int shirt;
    /** The torso drawn alone (what the picture would show without the arms in front of it). */
    BufferedImage torsoAlone;

    private HangingArmFigure(BufferedImage picture, SkeletonData rig, boolean[] torso, boolean[] armR,
                             double sx, double sy, int shirt) {
        this.picture = picture;
        this.rig = rig;
        this.torso = torso;
        this.armR = armR;
        this.width = picture.getWidth();
        this.height = picture.getHeight();
        this.shoulderX = sx;
        this.shoulderY = sy;
        this.shirt = shirt;
    }

    static HangingArmFigure draw(int variant) {
        int w = 260, h = 380;
        double cx = 130;
        double tw = variant >= 2 ? 100 : 84;          // torso width
        double tx0 = cx - tw / 2, tx1 = cx + tw / 2;
        double ty0 = 96, ty1 = 236;
        double armW = 26;
        double inset = variant >= 2 ? 14 : 10;        // how far the arm lies over the torso
        double axL = tx0 + inset - armW / 2, axR = tx1 - inset + armW / 2; // arm centre lines
        Color shirtC = new Color(196, 62, 58);
        Color sleeve = variant == 1 ? shirtC : new Color(64, 140, 84);
        Color skin = new Color(244, 200, 160), jeans = new Color(60, 90, 170), ink = new Color(40, 30, 35);

        Shape torsoS = new RoundRectangle2D.Double(tx0, ty0, tw, ty1 - ty0, 24, 24);
        Shape head = new Ellipse2D.Double(cx - 30, 22, 60, 64);
        Shape neck = new java.awt.geom.Rectangle2D.Double(cx - 10, 80, 20, 22);
        Shape legL = new RoundRectangle2D.Double(cx - 34, ty1 - 12, 30, 128, 10, 10);
        Shape legR = new RoundRectangle2D.Double(cx + 4, ty1 - 12, 30, 128, 10, 10);
        Shape[] arms = new Shape[2];
        Shape[] hands = new Shape[2];
        double[] ax = {axL, axR};
        for (int s = 0; s < 2; s++) {
            arms[s] = new RoundRectangle2D.Double(ax[s] - armW / 2, ty0 + 2, armW, 112, 20, 20);
            hands[s] = new Ellipse2D.Double(ax[s] - 14, ty0 + 104, 28, 30);
        }
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        fill(g, legL, jeans, ink);
        fill(g, legR, jeans, ink);
        fill(g, neck, skin, ink);
        BufferedImage alone = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (Graphics2D t : new Graphics2D[]{g, alone.createGraphics()}) {
            t.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            t.setStroke(new BasicStroke(3f));
            fill(t, torsoS, shirtC, ink);
            if (variant >= 2) {
                t.setColor(new Color(250, 236, 200));
                t.setClip(torsoS);
                for (double y = ty0 + 14; y < ty1 && variant == 2; y += 22) {
                    t.fill(new java.awt.geom.Rectangle2D.Double(tx0, y, tw, 9));
                }
                for (int y = (int) ty0; y < ty1 && variant == 3; y += 10) {
                    for (int x = (int) tx0 + (y - (int) ty0) % 20; x < tx1; x += 20) {
                        t.fill(new java.awt.geom.Rectangle2D.Double(x, y, 10, 10));
                    }
                }
                t.setClip(null);
                t.setColor(ink);
                t.draw(torsoS);
            }
        }
        fill(g, head, skin, ink);
        for (int s = 0; s < 2; s++) {
            fill(g, hands[s], skin, ink);
            fill(g, arms[s], sleeve, ink);
        }
        g.dispose();

        boolean[] torso = mask(torsoS, w, h);
        Area arm = new Area(arms[1]);
        arm.add(new Area(hands[1]));
        Area armWithOutline = new Area(new BasicStroke(3f).createStrokedShape(arm));
        armWithOutline.add(arm);
        boolean[] armR = mask(armWithOutline, w, h);

        double sy = ty0 + 12;
        SkeletonData rig = rig(cx, ty0, ty1, ax, sy);
        HangingArmFigure fig = new HangingArmFigure(img, rig, torso, armR, axR, sy, shirtC.getRGB());
        fig.torsoAlone = alone;
        return fig;
    }

    /** A biped rig over a figure: spine from (cx, ty1 - 10) up to (cx, ty0 + 6), arms hanging from (ax[s], sy), legs under the torso. */
    static SkeletonData rig(double cx, double ty0, double ty1, double[] ax, double sy) {
        List<BoneSpec> b = new ArrayList<>();
        b.add(bone("spine", null, cx, ty1 - 10, cx, ty0 + 6));
        b.add(bone("neck", "spine", cx, ty0 + 6, cx, 84));
        b.add(bone("head", "neck", cx, 84, cx, 34));
        String[] side = {"l", "r"};
        for (int s = 0; s < 2; s++) {
            String k = side[s];
            b.add(bone("shoulder_" + k, "spine", cx, ty0 + 6, ax[s], sy));
            b.add(bone("upper_arm_" + k, "shoulder_" + k, ax[s], sy, ax[s], sy + 52));
            b.add(bone("lower_arm_" + k, "upper_arm_" + k, ax[s], sy + 52, ax[s], sy + 104));
            b.add(bone("hand_" + k, "lower_arm_" + k, ax[s], sy + 104, ax[s], sy + 120));
        }
        for (int s = 0; s < 2; s++) {
            String k = side[s];
            double lx = s == 0 ? cx - 19 : cx + 19;
            b.add(bone("hip_" + k, "spine", cx, ty1 - 10, lx, ty1 + 2));
            b.add(bone("upper_leg_" + k, "hip_" + k, lx, ty1 + 2, lx, ty1 + 58));
            b.add(bone("lower_leg_" + k, "upper_leg_" + k, lx, ty1 + 58, lx, ty1 + 108));
            b.add(bone("foot_" + k, "lower_leg_" + k, lx, ty1 + 108, lx, ty1 + 112));
        }
        return SkeletonData.of("hanging", ordered(b));
    }

    /** The bones with draw orders like the default rig's: legs behind the torso, arms in front. */
    static List<BoneSpec> ordered(List<BoneSpec> b) {
        List<BoneSpec> ordered = new ArrayList<>();
        for (BoneSpec s : b) {
            int order = s.name().contains("arm") || s.name().contains("hand") ? 3
                    : s.name().contains("leg") || s.name().contains("foot") || s.name().startsWith("hip") ? 0
                    : s.name().equals("head") ? 2 : 1;
            ordered.add(new BoneSpec(s.name(), s.parent(), s.startX(), s.startY(), s.endX(), s.endY(), Double.NaN, order));
        }
        return ordered;
    }

    static BoneSpec bone(String name, String parent, double x0, double y0, double x1, double y1) {
        return new BoneSpec(name, parent, x0, y0, x1, y1, Double.NaN, null);
    }

    static void fill(Graphics2D g, Shape s, Color c, Color ink) {
        g.setColor(c);
        g.fill(s);
        g.setColor(ink);
        g.draw(s);
    }

    static boolean[] mask(Shape s, int w, int h) {
        boolean[] m = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                m[y * w + x] = s.contains(x + 0.5, y + 0.5);
            }
        }
        return m;
    }
}
