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

import org.posegen.skeleton.SkeletonData;

/**
 * A synthetic clip-art figure for the leg moves ({@link LegMove}): outlined, anti-aliased shapes,
 * the arms hanging clear of the body, the legs side by side under the torso, with the biped rig of
 * {@link HangingArmFigure#rig}. {@link Kind} says what the legs wear: trousers (one outlined shape,
 * joined above the crotch), a skirt over bare legs (the gap between the legs starts at its hem) or
 * shorts over bare legs (checked, so what a thigh uncovers continues a pattern).
 */
final class LegFigure {
    enum Kind {
        TROUSERS, SKIRT, SHORTS
    }

    private LegFigure() {
    }

    static PartFigures.Figure figure(Kind kind) {
        return new PartFigures.Figure("legs in " + kind.name().toLowerCase(java.util.Locale.ROOT),
                () -> PartFigures.bind(picture(kind), rig()));
    }

    private static final double CX = 130, TY0 = 96, TY1 = 236;

    static SkeletonData rig() {
        double tw = 84;
        return HangingArmFigure.rig(CX, TY0, TY1, new double[]{CX - tw / 2 - 16, CX + tw / 2 + 16}, TY0 + 12);
    }

    static BufferedImage picture(Kind kind) {
        int w = 260, h = 380;
        double tw = 84, tx0 = CX - tw / 2, tx1 = CX + tw / 2;
        Color shirt = new Color(196, 62, 58), skin = new Color(244, 200, 160), ink = new Color(40, 30, 35);
        Color jeans = new Color(60, 90, 170), skirtC = new Color(70, 120, 60), shoe = new Color(90, 50, 30);
        double legW = 32, top = TY1 - 14, bottom = 352;
        Shape legL = new RoundRectangle2D.Double(CX - 19 - legW / 2, top, legW, bottom - top, 10, 10);
        Shape legR = new RoundRectangle2D.Double(CX + 19 - legW / 2, top, legW, bottom - top, 10, 10);
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        for (double x : new double[]{CX - 19, CX + 19}) {
            HangingArmFigure.fill(g, new Ellipse2D.Double(x - 15, bottom - 10, 30, 18), shoe, ink);
        }
        if (kind == Kind.TROUSERS) {
            Area trousers = new Area(legL);
            trousers.add(new Area(legR));
            trousers.add(new Area(new Rectangle2D.Double(CX - 19 - legW / 2, top, 2 * 19 + legW, TY1 + 28 - top)));
            HangingArmFigure.fill(g, trousers, jeans, ink);
        } else {
            HangingArmFigure.fill(g, legL, skin, ink);
            HangingArmFigure.fill(g, legR, skin, ink);
            Path2D cloth = new Path2D.Double();
            if (kind == Kind.SKIRT) {
                cloth.moveTo(CX - 40, top);
                cloth.lineTo(CX + 40, top);
                cloth.lineTo(CX + 48, TY1 + 50);
                cloth.lineTo(CX - 48, TY1 + 50);
                cloth.closePath();
            } else {
                Area shorts = new Area(new Rectangle2D.Double(CX - 19 - legW / 2 - 2, top, legW + 4, 70));
                shorts.add(new Area(new Rectangle2D.Double(CX + 19 - legW / 2 - 2, top, legW + 4, 70)));
                shorts.add(new Area(new Rectangle2D.Double(CX - 19 - legW / 2 - 2, top, 2 * 19 + legW + 4, 40)));
                cloth.append(shorts, false);
            }
            g.setColor(kind == Kind.SKIRT ? skirtC : jeans);
            g.fill(cloth);
            if (kind == Kind.SHORTS) {
                g.setClip(cloth);
                g.setColor(new Color(230, 210, 90));
                for (int y = (int) top; y < TY1 + 60; y += 8) {
                    for (int x = (int) (CX - 40) + (y - (int) top) % 16; x < CX + 40; x += 16) {
                        g.fill(new Rectangle2D.Double(x, y, 8, 8));
                    }
                }
                g.setClip(null);
            }
            g.setColor(ink);
            g.draw(cloth);
        }
        HangingArmFigure.fill(g, new Rectangle2D.Double(CX - 10, 80, 20, 22), skin, ink);
        HangingArmFigure.fill(g, new RoundRectangle2D.Double(tx0, TY0, tw, TY1 - TY0, 24, 24), shirt, ink);
        HangingArmFigure.fill(g, new Ellipse2D.Double(CX - 30, 22, 60, 64), skin, ink);
        for (double ax : new double[]{tx0 - 16, tx1 + 16}) {
            HangingArmFigure.fill(g, new Ellipse2D.Double(ax - 14, TY0 + 104, 28, 30), skin, ink);
            HangingArmFigure.fill(g, new RoundRectangle2D.Double(ax - 13, TY0 + 2, 26, 112, 20, 20), shirt, ink);
        }
        g.dispose();
        return img;
    }
}
