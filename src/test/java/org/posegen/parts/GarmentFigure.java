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
 * A synthetic figure whose legs wear a garment drawn round both of them ({@link JoinedLegsTest}), in
 * the style of {@link LegFigure} (the same body, arms hanging clear, the rig of {@link LegFigure#rig}),
 * outlined or flat (no line at all). {@link Kind} says what: a long skirt to mid-calf over bare legs,
 * a coat to the knees over trousers, or trousers whose legs touch from the crotch to the knees and
 * part below them, drawn as two legs each in its own outline (a line between them) or as one shape,
 * or dark trousers whose legs touch along their whole length, each in its outline, over shoes that
 * touch too (the line between them is dark on dark cloth and no background shows between the legs).
 * The picture's pieces are kept: each leg's shape and the garment's colour, and {@link #crotchY}, the
 * row where the garment stops holding both legs (the skirt's or coat's hem, the trousers' knees; for
 * trousers touching along their whole length the shirt's hem, where the line between them begins).
 */
final class GarmentFigure {
    enum Kind {
        LONG_SKIRT, COAT, TROUSERS_LINE, TROUSERS_JOINED, TROUSERS_WHOLE
    }

    static final double CX = 130, TY0 = 96, TY1 = 236;
    private static final double KNEE = TY1 + 58, BOTTOM = 352;

    final Kind kind;
    final boolean outlined;
    final BufferedImage picture;
    /** Each leg's shape, left and right in the picture: where a leg's cloth or skin is drawn. */
    final Shape[] legs;
    /** The garment's fill colour (the skirt's, the coat's, the trousers'), opaque RGB. */
    final int garment;
    /** The colour the legs show below the garment (skin, trousers). */
    final int legColour;
    /** The row where the garment stops holding both legs. */
    final double crotchY;

    private GarmentFigure(Kind kind, boolean outlined) {
        this.kind = kind;
        this.outlined = outlined;
        Color shirt = new Color(196, 62, 58), skin = new Color(244, 200, 160), ink = new Color(40, 30, 35);
        Color jeans = new Color(60, 90, 170), skirtC = new Color(70, 120, 60), coat = new Color(150, 90, 40), shoe = new Color(90, 50, 30);
        Color navy = new Color(52, 70, 92), blackShoe = new Color(36, 32, 38); // dark: the outline is only about 35 grey levels darker
        boolean whole = kind == Kind.TROUSERS_WHOLE;
        boolean trousers = kind == Kind.TROUSERS_LINE || kind == Kind.TROUSERS_JOINED || whole;
        double top = TY1 - 14;
        legs = new Shape[2];
        for (int s = 0; s < 2; s++) {
            double sign = s == 0 ? -1 : 1;
            Path2D leg = new Path2D.Double();
            if (whole) { // touching at the middle from the hips to the feet
                leg.moveTo(CX + sign * 37, top);
                leg.lineTo(CX - sign * 1, top);
                leg.lineTo(CX - sign * 1, BOTTOM - 12);
                leg.lineTo(CX + sign * 37, BOTTOM - 12);
            } else if (trousers) { // touching at the middle down to the knees, apart below them
                leg.moveTo(CX + sign * 37, top);
                leg.lineTo(CX - sign * 1, top);
                leg.lineTo(CX - sign * 1, KNEE);
                leg.lineTo(CX + sign * 11, BOTTOM - 6);
                leg.lineTo(CX + sign * 42, BOTTOM - 6);
                leg.lineTo(CX + sign * 38, KNEE);
            } else { // bare legs a little apart
                leg.moveTo(CX + sign * 5, top);
                leg.lineTo(CX + sign * 33, top);
                leg.lineTo(CX + sign * 33, BOTTOM - 6);
                leg.lineTo(CX + sign * 5, BOTTOM - 6);
            }
            leg.closePath();
            legs[s] = leg;
        }
        Color legC = whole ? navy : trousers || kind == Kind.COAT ? jeans : skin;
        Color cloth = kind == Kind.LONG_SKIRT ? skirtC : kind == Kind.COAT ? coat : legC;
        garment = cloth.getRGB() & 0xFFFFFF;
        legColour = legC.getRGB() & 0xFFFFFF;
        double hem = kind == Kind.LONG_SKIRT ? TY1 + 85 : kind == Kind.COAT ? KNEE : KNEE;
        crotchY = whole ? TY1 : hem;
        int w = 260, h = 380;
        picture = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = picture.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        for (double x : new double[]{CX - 24, CX + 24}) {
            // under trousers touching along their length, shoes that overlap below the legs' ends, as clip art draws them
            fill(g, whole ? new Ellipse2D.Double(x + Math.signum(x - CX) * -10 - 22, BOTTOM - 20, 44, 24)
                    : new Ellipse2D.Double(x - 16, BOTTOM - 12, 32, 16), whole ? blackShoe : shoe, ink);
        }
        if (kind == Kind.TROUSERS_JOINED) {
            Area both = new Area(legs[0]);
            both.add(new Area(legs[1]));
            fill(g, both, legC, ink);
        } else {
            fill(g, legs[0], legC, ink);
            fill(g, legs[1], legC, ink);
        }
        if (kind == Kind.LONG_SKIRT) {
            Path2D skirt = new Path2D.Double();
            skirt.moveTo(CX - 42, top);
            skirt.lineTo(CX + 42, top);
            skirt.lineTo(CX + 62, hem);
            skirt.lineTo(CX - 62, hem);
            skirt.closePath();
            fill(g, skirt, skirtC, ink);
        }
        Shape torso = new RoundRectangle2D.Double(CX - 42, TY0, 84, TY1 - TY0, 24, 24);
        if (kind == Kind.COAT) {
            Area coatS = new Area(torso);
            Path2D skirtPart = new Path2D.Double();
            skirtPart.moveTo(CX - 42, TY1 - 20);
            skirtPart.lineTo(CX + 42, TY1 - 20);
            skirtPart.lineTo(CX + 50, hem);
            skirtPart.lineTo(CX - 50, hem);
            skirtPart.closePath();
            coatS.add(new Area(skirtPart));
            fill(g, coatS, coat, ink);
        } else {
            fill(g, torso, shirt, ink);
        }
        fill(g, new Rectangle2D.Double(CX - 10, 80, 20, 22), skin, ink);
        fill(g, new Ellipse2D.Double(CX - 30, 22, 60, 64), skin, ink);
        Color sleeve = kind == Kind.COAT ? coat : shirt;
        for (double ax : new double[]{CX - 58, CX + 58}) {
            fill(g, new Ellipse2D.Double(ax - 14, TY0 + 104, 28, 30), skin, ink);
            fill(g, new RoundRectangle2D.Double(ax - 13, TY0 + 2, 26, 112, 20, 20), sleeve, ink);
        }
        g.dispose();
    }

    private void fill(Graphics2D g, Shape s, Color c, Color ink) {
        g.setColor(c);
        g.fill(s);
        if (outlined) {
            g.setColor(ink);
            g.draw(s);
        }
    }

    static GarmentFigure draw(Kind kind, boolean outlined) {
        return new GarmentFigure(kind, outlined);
    }

    String name() {
        return kind.name().toLowerCase(java.util.Locale.ROOT).replace('_', ' ') + (outlined ? "" : ", flat");
    }

    PartFigures.Figure figure() {
        return new PartFigures.Figure(name(), () -> PartFigures.bind(picture, rig()));
    }

    static SkeletonData rig() {
        return LegFigure.rig();
    }
}
