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
        g.dispose();
        return img;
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
