package org.posegen.skeleton.fit;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;

/**
 * A biped character drawn by program, with its 20 joints known exactly where the fit's convention
 * puts them: the head's ends at the top of the head and the chin, shoulders and hips one limb half
 * width inside the torso's corners, hands and feet ending at their farthest outline point.
 * Proportions are fractions of the figure's height; angles in degrees.
 */
public final class SyntheticFigure {
    final String name;
    // picture
    int width, height;
    double figureHeight, top;
    public double centreX;
    // proportions (fractions of the figure height)
    double headRadius = 0.07, headAspect = 0.9, neck = 0.03, torsoHalfWidth = 0.09, torso = 0.30;
    double armHalf = 0.022, upperArm = 0.16, lowerArm = 0.14, hand = 0.05, handRadius = 0.03;
    double legHalf = 0.032, upperLeg = 0.21, lowerLeg = 0.2, foot = 0.06, footRadius = 0.025;
    double hipInset = 1.0; // hips' distance from the torso side, in leg half widths
    // pose
    double armDown = 0, elbowBend = 0, legSpread = 4, kneeBend = 0;
    boolean feetFront;
    /**
     * The left arm (the picture's left) drawn over the torso, with its own outline, instead of under
     * it, posed by its own angles: {@code leftArmDown} below horizontal, the forearm turned in by
     * {@code overBend} more.
     */
    boolean leftArmOver;
    double leftArmDown = 85, overBend = 70;
    /**
     * A skirt (null: none) tucked under the torso's bottom, down to {@code skirtHem} below the hip
     * joints, flaring by {@code skirtFlare} beyond the torso's sides at the hem: it hides the hips
     * and the tops of the legs, which emerge below it.
     */
    Color skirt;
    double skirtHem = 0.14, skirtFlare = 0.02;
    /**
     * The arms (with their own outlines) and the hands drawn last, over the torso and the legs, so a
     * hand on the hip or the thigh lies over the shirt or the trousers: hands of shape
     * {@link #handShape}, turned {@code handTurn} degrees further than the forearm, on forearms in the
     * shirt's colour when {@code sleeves}. The wrist is where the forearm meets the hand, the tip the
     * hand's point farthest from it; {@link #hands} holds each hand's drawn region (outline included).
     */
    boolean armsOver, sleeves;
    HandShape handShape = HandShape.CAPSULE;
    double handTurn;
    /** The picture's left and right hand as drawn (with the outline), set by {@link #draw()} when {@link #armsOver}. */
    final java.awt.geom.Area[] hands = new java.awt.geom.Area[2];

    /** How a hand is drawn: the set's usual capsule, a disc, a mitten with a thumb, a palm with four fingers. */
    enum HandShape { CAPSULE, ROUND, MITTEN, FINGERS }

    /** The torso drawn on down as a long coat to {@code coatHem} below the hip joints (0: a shirt ending at the hips), {@code coatFlare} wider each side there. */
    double coatHem, coatFlare;
    // look
    double outline = 0;
    Color outlineColour = new Color(40, 30, 30), skin = new Color(240, 200, 160), shirt = new Color(200, 60, 60),
            trousers = new Color(50, 80, 160), shoes = new Color(80, 50, 30);

    public final double[] joints = new double[40];

    /** A figure {@code figureHeight} tall centred in a picture of the given size. */
    public SyntheticFigure(String name, int width, int height, double figureHeight) {
        this.name = name;
        this.width = width;
        this.height = height;
        this.figureHeight = figureHeight;
        this.top = (height - figureHeight) / 2;
        this.centreX = width / 2.0;
    }

    /** Draws the figure and fills {@link #joints}. */
    public BufferedImage draw() {
        double u = figureHeight;
        double ow = outline;
        double hr = headRadius * u, ha = hr * headAspect;
        double headCy = top + ow + hr;
        double chin = headCy + hr;
        double torsoTop = chin + neck * u, torsoBottom = torsoTop + torso * u;
        double tw = torsoHalfWidth * u, ra = armHalf * u, rl = legHalf * u;
        set(3, centreX, top);
        set(2, centreX, chin);
        double shY = torsoTop + ra;
        double[] shL = {centreX - (tw - ra), shY}, shR = {centreX + (tw - ra), shY};
        double hipY = torsoBottom - rl;
        double[] hipL = {centreX - (tw - hipInset * rl), hipY}, hipR = {centreX + (tw - hipInset * rl), hipY};
        set(1, centreX, shY);
        set(0, centreX, hipY);
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        double[][] over = new double[4][]; // the left arm's shoulder, elbow, wrist and hand, drawn last
        double[][][] lateArms = new double[2][][]; // with armsOver, each arm's shoulder, elbow, wrist and the hand's direction
        for (int pass = 0; pass < 2; pass++) {
            double grow = pass == 0 ? ow : 0;
            for (int side = -1; side <= 1; side += 2) {
                double[] hip = side < 0 ? hipL : hipR, sh = side < 0 ? shL : shR;
                int lj = side < 0 ? 12 : 16, aj = side < 0 ? 4 : 8;
                // leg
                double a = Math.toRadians(legSpread);
                double[] knee = {hip[0] + side * Math.sin(a) * upperLeg * u, hip[1] + Math.cos(a) * upperLeg * u};
                double a2 = a - Math.toRadians(kneeBend); // a bent knee turns the shin inwards
                double[] ankle = {knee[0] + side * Math.sin(a2) * lowerLeg * u, knee[1] + Math.cos(a2) * lowerLeg * u};
                double[] toe;
                double fr = footRadius * u;
                if (feetFront) {
                    toe = new double[]{ankle[0], ankle[1] + foot * u};
                } else {
                    toe = new double[]{ankle[0] + side * foot * u, ankle[1] + 0.4 * fr};
                }
                double fdx = toe[0] - ankle[0], fdy = toe[1] - ankle[1], fl = Math.hypot(fdx, fdy);
                if (pass == 1) {
                    set(lj, hip);
                    set(lj + 1, knee);
                    set(lj + 2, ankle);
                    set(lj + 3, toe[0] + fdx / fl * (fr + ow), toe[1] + fdy / fl * (fr + ow));
                }
                stroke(g, pass == 0 ? outlineColour : trousers, 2 * (rl + grow), hip, knee, ankle);
                stroke(g, pass == 0 ? outlineColour : shoes, 2 * (fr + grow), ankle, toe);
                // arm: armDown degrees below horizontal, outwards
                boolean across = side < 0 && leftArmOver;
                double b = Math.toRadians(across ? leftArmDown : armDown);
                double[] elbow = {sh[0] + side * Math.cos(b) * upperArm * u, sh[1] + Math.sin(b) * upperArm * u};
                double b2 = b + Math.toRadians(across ? overBend : elbowBend);
                double[] wrist = {elbow[0] + side * Math.cos(b2) * lowerArm * u, elbow[1] + Math.sin(b2) * lowerArm * u};
                double hrr = handRadius * u;
                double hl = hand * u - hrr;
                double[] handC = {wrist[0] + side * Math.cos(b2) * hl, wrist[1] + Math.sin(b2) * hl};
                if (pass == 1) {
                    set(aj, sh);
                    set(aj + 1, elbow);
                    set(aj + 2, wrist);
                    set(aj + 3, handC[0] + side * Math.cos(b2) * (hrr + ow), handC[1] + Math.sin(b2) * (hrr + ow));
                }
                if (armsOver) {
                    lateArms[(side + 1) / 2] = new double[][]{sh, elbow, wrist, {side * Math.cos(b2 + Math.toRadians(handTurn)),
                            Math.sin(b2 + Math.toRadians(handTurn))}};
                    continue;
                }
                if (across) {
                    over = new double[][]{sh, elbow, wrist, handC};
                    continue;
                }
                arm(g, pass, grow, ra, hrr, sh, elbow, wrist, handC);
            }
            if (skirt != null) {
                double hem = hipY + skirtHem * u, flare = tw + skirtFlare * u + grow;
                Path2D.Double k = new Path2D.Double();
                k.moveTo(centreX - tw - grow, torsoBottom - 0.3 * tw);
                k.lineTo(centreX + tw + grow, torsoBottom - 0.3 * tw);
                k.lineTo(centreX + flare, hem + grow);
                k.lineTo(centreX - flare, hem + grow);
                k.closePath();
                g.setColor(pass == 0 ? outlineColour : skirt);
                g.fill(k);
            }
            g.setColor(pass == 0 ? outlineColour : shirt);
            g.fill(new RoundRectangle2D.Double(centreX - tw - grow, torsoTop - grow, 2 * (tw + grow), torsoBottom - torsoTop + 2 * grow,
                    0.6 * tw, 0.6 * tw));
            if (coatHem > 0) {
                double hem = hipY + coatHem * u, flare = tw + coatFlare * u + grow;
                Path2D.Double k = new Path2D.Double();
                k.moveTo(centreX - tw - grow, torsoTop + 0.5 * tw);
                k.lineTo(centreX + tw + grow, torsoTop + 0.5 * tw);
                k.lineTo(centreX + flare, hem + grow);
                k.lineTo(centreX - flare, hem + grow);
                k.closePath();
                g.fill(k);
            }
            g.setColor(pass == 0 ? outlineColour : skin);
            double nw = 0.4 * ha;
            g.fill(new java.awt.geom.Rectangle2D.Double(centreX - nw - grow, headCy, 2 * (nw + grow), torsoTop - headCy + 1));
            g.fill(new Ellipse2D.Double(centreX - ha - grow, headCy - hr - grow, 2 * (ha + grow), 2 * (hr + grow)));
        }
        for (int pass = 0; pass < 2 && leftArmOver; pass++) {
            arm(g, pass, pass == 0 ? ow : 0, ra, handRadius * u, over[0], over[1], over[2], over[3]);
        }
        for (int i = 0; i < 2 && armsOver; i++) {
            double[][] a = lateArms[i];
            for (int pass = 0; pass < 2; pass++) {
                double grow = pass == 0 ? ow : 0;
                stroke(g, pass == 0 ? outlineColour : shirt, 2 * (ra + grow), a[0], a[1]);
                stroke(g, pass == 0 ? outlineColour : sleeves ? shirt : skin, 2 * (ra * 0.85 + grow), a[1], a[2]);
            }
            hands[i] = hand(g, a[2], a[3], u, ow);
            double[] tip = farthest(hands[i], a[2]);
            set(7 + 4 * i, tip[0], tip[1]);
        }
        g.dispose();
        return img;
    }

    /**
     * Draws a hand of {@link #handShape} from {@code wrist} along unit {@code d}, {@code hand} long and
     * {@code 2 handRadius} wide (fractions of {@code u}), outline then fill per piece (so the fingers
     * show the lines between them); returns its region with the outline.
     */
    private java.awt.geom.Area hand(Graphics2D g, double[] wrist, double[] d, double u, double ow) {
        double len = hand * u, r = handRadius * u, nx = -d[1], ny = d[0];
        java.util.List<double[]> pieces = new java.util.ArrayList<>(); // x0, y0, x1, y1, half width
        switch (handShape) {
            case ROUND -> pieces.add(new double[]{wrist[0] + r * d[0], wrist[1] + r * d[1], wrist[0] + r * d[0], wrist[1] + r * d[1], r});
            case MITTEN -> {
                pieces.add(new double[]{wrist[0] + r * d[0], wrist[1] + r * d[1], wrist[0] + (len - r) * d[0], wrist[1] + (len - r) * d[1], r});
                double up = ny <= 0 ? 1 : -1; // the thumb on the hand's upper side
                double[] t0 = {wrist[0] + 0.35 * len * d[0], wrist[1] + 0.35 * len * d[1]};
                double tx = 0.6 * d[0] + up * 0.8 * nx, ty = 0.6 * d[1] + up * 0.8 * ny;
                pieces.add(new double[]{t0[0], t0[1], t0[0] + 0.45 * len * tx, t0[1] + 0.45 * len * ty, 0.4 * r});
            }
            case FINGERS -> {
                double palm = 0.5 * len;
                pieces.add(new double[]{wrist[0] + r * d[0], wrist[1] + r * d[1], wrist[0] + Math.max(r, palm - 0.5 * r) * d[0],
                        wrist[1] + Math.max(r, palm - 0.5 * r) * d[1], r});
                double[] lengths = {0.38, 0.5, 0.46, 0.36};
                for (int k = 0; k < 4; k++) {
                    double o = (-0.75 + 0.5 * k) * r, fl = lengths[k] * len, fr = 0.24 * r;
                    double[] f0 = {wrist[0] + (palm - fr) * d[0] + o * nx, wrist[1] + (palm - fr) * d[1] + o * ny};
                    pieces.add(new double[]{f0[0], f0[1], f0[0] + fl * d[0], f0[1] + fl * d[1], fr});
                }
            }
            default -> pieces.add(new double[]{wrist[0], wrist[1], wrist[0] + (len - r) * d[0], wrist[1] + (len - r) * d[1], r});
        }
        java.awt.geom.Area region = new java.awt.geom.Area();
        for (double[] p : pieces) {
            double[] a = {p[0], p[1]}, b = {p[2], p[3]};
            if (ow > 0) {
                stroke(g, outlineColour, 2 * (p[4] + ow), a, b);
            }
            stroke(g, skin, 2 * p[4], a, b);
            BasicStroke s = new BasicStroke((float) (2 * (p[4] + ow)), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
            region.add(new java.awt.geom.Area(s.createStrokedShape(new Line2D.Double(a[0], a[1], b[0] + 1e-3 * d[0], b[1] + 1e-3 * d[1]))));
        }
        return region;
    }

    /** The point of {@code region} farthest from {@code from}, to a quarter of a pixel. */
    private static double[] farthest(java.awt.geom.Area region, double[] from) {
        java.awt.geom.Rectangle2D box = region.getBounds2D();
        double[] best = from;
        double far = -1;
        for (double y = box.getMinY(); y <= box.getMaxY(); y += 0.25) {
            for (double x = box.getMinX(); x <= box.getMaxX(); x += 0.25) {
                double d = Math.hypot(x - from[0], y - from[1]);
                if (d > far && region.contains(x, y)) {
                    far = d;
                    best = new double[]{x, y};
                }
            }
        }
        return best;
    }

    private void arm(Graphics2D g, int pass, double grow, double ra, double hrr, double[] sh, double[] elbow, double[] wrist, double[] handC) {
        stroke(g, pass == 0 ? outlineColour : shirt, 2 * (ra + grow), sh, elbow);
        stroke(g, pass == 0 ? outlineColour : skin, 2 * (ra * 0.85 + grow), elbow, wrist);
        stroke(g, pass == 0 ? outlineColour : skin, 2 * (hrr + grow), wrist, handC);
    }

    private static void stroke(Graphics2D g, Color c, double width, double[]... pts) {
        Path2D.Double p = new Path2D.Double();
        p.moveTo(pts[0][0], pts[0][1]);
        for (int i = 1; i < pts.length; i++) {
            p.lineTo(pts[i][0], pts[i][1]);
        }
        g.setColor(c);
        g.setStroke(new BasicStroke((float) width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(pts.length == 2 ? new Line2D.Double(pts[0][0], pts[0][1], pts[1][0], pts[1][1]) : p);
    }

    private void set(int j, double[] p) {
        set(j, p[0], p[1]);
    }

    private void set(int j, double x, double y) {
        joints[2 * j] = x;
        joints[2 * j + 1] = y;
    }
}
