package org.posegen.parts;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;

import org.posegen.skeleton.SkeletonData;

/**
 * A synthetic figure whose sleeves have the shirt's colour and no seam: torso, shoulders and arms are
 * one outlined shape of one colour (the only line is the silhouette), each arm hanging a small gap
 * away from the torso below its armpit, with the biped rig of {@link HangingArmFigure#rig}. The cut
 * between an upper arm and the torso can only follow the shape: the shortest way is straight across
 * the arm at the armpit. Lengths in pixels.
 */
final class SeamlessSleeveFigure {
    final BufferedImage picture;
    final SkeletonData rig;
    /** The arm's width and where the right arm's armpit is (the inner corner where arm and body part). */
    final double armWidth, armpitX, armpitY;

    private SeamlessSleeveFigure(BufferedImage picture, SkeletonData rig, double armWidth, double armpitX, double armpitY) {
        this.picture = picture;
        this.rig = rig;
        this.armWidth = armWidth;
        this.armpitX = armpitX;
        this.armpitY = armpitY;
    }

    /** {@code armpit}: how far below the shoulders' top the arm leaves the body. */
    static SeamlessSleeveFigure draw(double armpit) {
        int w = 260, h = 380;
        double cx = 130, tw = 84, tx0 = cx - tw / 2, tx1 = cx + tw / 2, ty0 = 96, ty1 = 236;
        double armW = 26, gap = 8;
        double[] ax = {tx0 - gap - armW / 2, tx1 + gap + armW / 2};
        Color shirt = new Color(196, 62, 58), skin = new Color(244, 200, 160), jeans = new Color(60, 90, 170);
        Color ink = new Color(40, 30, 35);
        Area body = new Area(new RoundRectangle2D.Double(tx0, ty0, tw, ty1 - ty0, 24, 24));
        body.add(new Area(new RoundRectangle2D.Double(tx0 - gap - armW, ty0, tw + 2 * (gap + armW), armpit, 20, 20)));
        for (double x : ax) {
            body.add(new Area(new RoundRectangle2D.Double(x - armW / 2, ty0, armW, 112, 20, 20)));
        }
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        HangingArmFigure.fill(g, new RoundRectangle2D.Double(cx - 34, ty1 - 12, 30, 128, 10, 10), jeans, ink);
        HangingArmFigure.fill(g, new RoundRectangle2D.Double(cx + 4, ty1 - 12, 30, 128, 10, 10), jeans, ink);
        HangingArmFigure.fill(g, new Rectangle2D.Double(cx - 10, 80, 20, 22), skin, ink);
        HangingArmFigure.fill(g, new Ellipse2D.Double(cx - 30, 22, 60, 64), skin, ink);
        for (double x : ax) {
            HangingArmFigure.fill(g, new Ellipse2D.Double(x - 14, ty0 + 104, 28, 30), skin, ink);
        }
        HangingArmFigure.fill(g, body, shirt, ink);
        g.dispose();
        return new SeamlessSleeveFigure(img, HangingArmFigure.rig(cx, ty0, ty1, ax, ty0 + 12), armW, ax[1] - armW / 2, ty0 + armpit);
    }
}
