package org.posegen.assets;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.Arc2D;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.QuadCurve2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;

import static org.posegen.assets.DefaultCharacterPainter.*;

/**
 * The default character's drawing steps, back to front, in the design coordinates of
 * {@link DefaultCharacterPainter} (640 x 720): trousers and shoes, neck, torso, belt, arms and head,
 * each limb drawn around the straight line of its rig bone with round joints, so the rig fits by
 * construction. Only Java2D; deterministic.
 */
final class CharacterDrawing {
    private static final Color OUTLINE = new Color(0x2E2330);
    private static final Color SKIN = new Color(0xF7C9A3);
    private static final Color SKIN_SHADE = new Color(0xE3A47E);
    private static final Color CHEEK = new Color(0xF28C8C);
    private static final Color HAIR = new Color(0x6B3F26);
    private static final Color HAIR_LIGHT = new Color(0x8D5A3B);
    private static final Color SHIRT = new Color(0xE8594F);
    private static final Color SHIRT_DARK = new Color(0xB83D3A);
    private static final Color STRIPE = new Color(0xFFF0D2);
    private static final Color TROUSERS = new Color(0x3E63A8);
    private static final Color TROUSERS_DARK = new Color(0x2D4A82);
    private static final Color BELT = new Color(0x5C3B24);
    private static final Color BUCKLE = new Color(0xF2C14E);
    private static final Color SHOE = new Color(0x5A3825);
    private static final Color SHOE_LIGHT = new Color(0x7A5036);
    private static final Color SOLE = new Color(0xEFE6D8);
    private static final Color EYE_WHITE = Color.WHITE;
    private static final Color PUPIL = new Color(0x2B2233);
    private static final Color MOUTH = new Color(0x8E2B34);
    private static final Color TONGUE = new Color(0xE86F7A);

    private static final float LINE = 4.5f;
    private static final float THIN = 2.5f;

    private final Graphics2D g;

    CharacterDrawing(Graphics2D g) {
        this.g = g;
    }

    void paint() {
        trousers();
        for (int side = 0; side < 2; side++) {
            shoe(side == 1);
        }
        neck();
        torso();
        belt();
        for (int side = 0; side < 2; side++) {
            arm(side == 1);
        }
        head();
    }

    // ---------------------------------------------------------------- legs
    private void trousers() {
        Path2D pelvis = new Path2D.Double();
        pelvis.moveTo(270, 388);
        pelvis.lineTo(370, 388);
        pelvis.quadTo(378, 410, 377, 432);
        pelvis.lineTo(CX, 456);
        pelvis.lineTo(263, 432);
        pelvis.quadTo(262, 410, 270, 388);
        pelvis.closePath();
        Area all = new Area(pelvis);
        Area[] legs = new Area[2];
        for (int side = 0; side < 2; side++) {
            boolean m = side == 1;
            int[] hip = mirror(HIP_L, m), knee = mirror(KNEE_L, m), ankle = mirror(ANKLE_L, m);
            Area leg = capsule(hip, 28, knee, 23);
            leg.add(circle(knee, 23));
            leg.add(capsule(knee, 22, ankle, 20));
            legs[side] = leg;
            all.add(leg);
        }
        fill(all, TROUSERS);
        // shading on the inner side of each leg and details, clipped to the trousers
        Shape oldClip = g.getClip();
        g.clip(all);
        for (int side = 0; side < 2; side++) {
            boolean m = side == 1;
            int[] hip = mirror(HIP_L, m), knee = mirror(KNEE_L, m), ankle = mirror(ANKLE_L, m);
            double sgn = m ? -1 : 1; // towards the body centre
            // outer side seam
            g.setStroke(new BasicStroke(THIN, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.setColor(TROUSERS_DARK);
            Path2D seam = new Path2D.Double();
            seam.moveTo(hip[0] - sgn * 18, hip[1] - 8);
            seam.lineTo(knee[0] - sgn * 15, knee[1]);
            seam.lineTo(ankle[0] - sgn * 13, ankle[1] - 10);
            g.draw(seam);
            // knee patch: a small rounded rectangle across the knee
            AffineTransform at = g.getTransform();
            g.translate(knee[0], knee[1]);
            g.rotate(Math.atan2(ankle[1] - hip[1], ankle[0] - hip[0]) - Math.PI / 2);
            RoundRectangle2D patch = new RoundRectangle2D.Double(-14, -12, 28, 24, 10, 10);
            g.setColor(new Color(0x4D74BD));
            g.fill(patch);
            g.setColor(TROUSERS_DARK);
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND,
                    1f, new float[] {4f, 4f}, 0f));
            g.draw(new RoundRectangle2D.Double(-10.5, -8.5, 21, 17, 7, 7));
            g.setTransform(at);
            // hem cuff
            g.setColor(TROUSERS_DARK);
            g.setStroke(new BasicStroke(3f));
            g.draw(new Line2D.Double(ankle[0] - 22, ankle[1] - 14, ankle[0] + 22, ankle[1] - 14));
            // pocket curve at the hip
            g.setStroke(new BasicStroke(THIN, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(new QuadCurve2D.Double(CX - sgn * 44, 404, CX - sgn * 36, 420, CX - sgn * 52, 428));
        }
        // fly
        g.setColor(TROUSERS_DARK);
        g.setStroke(new BasicStroke(THIN, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new QuadCurve2D.Double(CX + 2, 400, CX + 12, 428, CX, 446));
        g.setClip(oldClip);
        outline(all, LINE);
    }

    private void shoe(boolean m) {
        int[] ankle = mirror(ANKLE_L, m), toe = mirror(TOE_L, m);
        double dir = m ? 1 : -1; // toes point outwards
        double heelX = ankle[0] - dir * 6;
        Area shoe = new Area(new Ellipse2D.Double(heelX - 19, 652, 38, 50));
        shoe.add(new Area(new Ellipse2D.Double(toe[0] - 26, 670, 52, 32)));
        Path2D bridge = new Path2D.Double();
        bridge.moveTo(heelX, 654);
        bridge.lineTo(toe[0] + dir * 6, 672);
        bridge.lineTo(toe[0], 702);
        bridge.lineTo(heelX, 702);
        bridge.closePath();
        shoe.add(new Area(bridge));
        shoe.subtract(new Area(new Rectangle2D.Double(0, 700, DESIGN_WIDTH, 40)));
        fill(shoe, SHOE);
        Shape old = g.getClip();
        g.clip(shoe);
        // sole
        g.setColor(SOLE);
        g.fill(new Rectangle2D.Double(0, 691, DESIGN_WIDTH, 12));
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(THIN));
        g.draw(new Line2D.Double(0, 691, DESIGN_WIDTH, 691));
        // toe cap shine
        g.setColor(SHOE_LIGHT);
        g.fill(new Ellipse2D.Double(toe[0] - 14 + dir * 2, 675, 18, 9));
        g.setClip(old);
        // laces
        g.setColor(SOLE);
        g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (int i = 0; i < 3; i++) {
            double x = ankle[0] + dir * (4 + i * 9);
            double y = 662 + i * 5;
            g.draw(new Line2D.Double(x + dir * 6, y - 2, x - dir * 6, y + 2));
        }
        outline(shoe, LINE);
    }

    private void belt() {
        RoundRectangle2D belt = new RoundRectangle2D.Double(265, 377, 110, 22, 8, 8);
        fill(belt, BELT);
        outline(belt, 3.5f);
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(2f));
        for (int x : new int[] {285, 355}) { // belt loops
            g.draw(new Line2D.Double(x, 377, x, 399));
        }
        RoundRectangle2D buckle = new RoundRectangle2D.Double(CX - 15, 379, 30, 18, 5, 5);
        fill(buckle, BUCKLE);
        outline(buckle, 3f);
        g.setColor(BELT);
        g.fill(new RoundRectangle2D.Double(CX - 8, 384, 16, 8, 3, 3));
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(2f));
        g.draw(new Line2D.Double(CX, 384, CX + 6, 388));
    }

    // ---------------------------------------------------------------- body
    private void neck() {
        RoundRectangle2D neck = new RoundRectangle2D.Double(CX - 19, 150, 38, 72, 12, 12);
        fill(neck, SKIN);
        g.setColor(SKIN_SHADE);
        g.fill(new Ellipse2D.Double(CX - 19, 160, 38, 26)); // shadow below the chin
        outline(neck, LINE);
    }

    private Area torsoShape() {
        Path2D p = new Path2D.Double();
        p.moveTo(CX - 26, 203);
        p.lineTo(272, 207);
        p.quadTo(250, 212, 250, 240);
        p.lineTo(268, 392);
        p.lineTo(372, 392);
        p.lineTo(390, 240);
        p.quadTo(390, 212, 368, 207);
        p.lineTo(CX + 26, 203);
        p.closePath();
        return new Area(p);
    }

    private void torso() {
        Area torso = torsoShape();
        fill(torso, SHIRT);
        Shape old = g.getClip();
        g.clip(torso);
        g.setColor(STRIPE);
        for (int y = 236; y < 392; y += 30) {
            g.fill(new Rectangle2D.Double(0, y, DESIGN_WIDTH, 11));
        }
        // side shading
        g.setColor(new Color(0, 0, 0, 28));
        g.fill(new Rectangle2D.Double(0, 0, 268, DESIGN_HEIGHT));
        g.fill(new Rectangle2D.Double(372, 0, 300, DESIGN_HEIGHT));
        // round neckline showing skin, with a collar rim
        Ellipse2D neckline = new Ellipse2D.Double(CX - 24, 190, 48, 34);
        g.setColor(SKIN);
        g.fill(neckline);
        g.setColor(SHIRT_DARK);
        g.setStroke(new BasicStroke(7f));
        g.draw(neckline);
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(THIN));
        g.draw(new Ellipse2D.Double(CX - 27.5, 186.5, 55, 41));
        // chest pocket
        RoundRectangle2D pocket = new RoundRectangle2D.Double(340, 262, 28, 30, 6, 6);
        g.setColor(SHIRT_DARK);
        g.fill(pocket);
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(THIN));
        g.draw(pocket);
        g.setClip(old);
        outline(torso, LINE);
    }

    // ---------------------------------------------------------------- arms
    private void arm(boolean m) {
        int[] sh = mirror(SHOULDER_L, m), el = mirror(ELBOW_L, m), wr = mirror(WRIST_L, m);
        int[] tip = mirror(HAND_TIP_L, m);
        // bare arm: upper arm and forearm with a round elbow
        Area arm = capsule(sh, 17, el, 15);
        arm.add(circle(el, 15));
        arm.add(capsule(el, 15, wr, 12));
        fill(arm, SKIN);
        outline(arm, LINE);
        hand(wr, tip, m);

        // short sleeve over the upper part of the upper arm, flat cuff
        double len = Math.hypot(el[0] - sh[0], el[1] - sh[1]);
        double ux = (el[0] - sh[0]) / len, uy = (el[1] - sh[1]) / len;
        double cuff = 0.62 * len;
        Area sleeve = capsule(sh, 22, el, 20);
        sleeve.intersect(halfPlaneBefore(sh, ux, uy, cuff));
        fill(sleeve, SHIRT);
        Shape old = g.getClip();
        g.clip(sleeve);
        g.setColor(STRIPE);
        // stripes perpendicular to the bone
        for (double d = 14; d < cuff; d += 22) {
            Path2D band = bandAcross(sh, ux, uy, d, 8, 40);
            g.fill(band);
        }
        // cuff band
        g.setColor(SHIRT_DARK);
        g.fill(bandAcross(sh, ux, uy, cuff - 7, 7, 40));
        g.setClip(old);
        outline(sleeve, LINE);
    }

    private void hand(int[] wr, int[] tip, boolean m) {
        double len = Math.hypot(tip[0] - wr[0], tip[1] - wr[1]);
        AffineTransform at = g.getTransform();
        g.translate(wr[0], wr[1]);
        g.rotate(Math.atan2(tip[1] - wr[1], tip[0] - wr[0]));
        // hand frame: x runs along the bone from the wrist; screen-up is +y on the left hand
        // and -y on the right hand
        double up = m ? -1 : 1;
        Area palm = new Area(new Ellipse2D.Double(-6, -16, len + 15, 32));
        Area thumb = capsule(new int[] {6, (int) (up * 6)}, 7.5, new int[] {20, (int) (up * 20)}, 6.5);
        Area hand = new Area(palm);
        hand.add(thumb);
        fill(hand, SKIN);
        outline(hand, LINE);
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(THIN, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        // thumb crease and knuckle lines at the finger tips
        g.draw(new QuadCurve2D.Double(12, up * 12, 18, up * 8, 25, up * 10));
        for (double y : new double[] {-2, -9}) {
            double yy = y * up;
            g.draw(new Line2D.Double(len - 1, yy, len + 7, yy));
        }
        g.setTransform(at);
    }

    // ---------------------------------------------------------------- head
    private void head() {
        // ears
        for (int side = 0; side < 2; side++) {
            double x = side == 0 ? 256 : 384;
            Ellipse2D ear = new Ellipse2D.Double(x - 14, 100, 28, 36);
            fill(ear, SKIN);
            outline(ear, LINE);
            g.setColor(SKIN_SHADE);
            g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(new Arc2D.Double(x - 7, 109, 14, 18, side == 0 ? 90 : -90, 180, Arc2D.OPEN));
        }
        Ellipse2D face = new Ellipse2D.Double(CX - 63, 46, 126, 132);
        fill(face, SKIN);
        outline(face, LINE);
        // hair: the top of a slightly larger head, cut off by a wavy fringe, plus a tuft
        Area hair = new Area(new Ellipse2D.Double(CX - 68, 38, 136, 124));
        Path2D below = new Path2D.Double();
        below.moveTo(CX - 80, 112);
        below.lineTo(CX - 64, 104);
        below.quadTo(CX - 52, 78, CX - 30, 84);
        below.quadTo(CX - 14, 92, CX - 6, 80);
        below.quadTo(CX + 10, 90, CX + 26, 82);
        below.quadTo(CX + 52, 76, CX + 64, 104);
        below.lineTo(CX + 80, 112);
        below.lineTo(CX + 80, 200);
        below.lineTo(CX - 80, 200);
        below.closePath();
        hair.subtract(new Area(below));
        Path2D tuft = new Path2D.Double();
        tuft.moveTo(CX - 20, 46);
        tuft.quadTo(CX - 14, 22, CX + 4, 18);
        tuft.quadTo(CX - 2, 30, CX + 6, 40);
        tuft.quadTo(CX + 18, 24, CX + 34, 28);
        tuft.quadTo(CX + 24, 36, CX + 26, 48);
        tuft.closePath();
        hair.add(new Area(tuft));
        fill(hair, HAIR);
        Shape old = g.getClip();
        g.clip(hair);
        g.setColor(HAIR_LIGHT);
        g.setStroke(new BasicStroke(5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new Arc2D.Double(CX - 50, 50, 70, 60, 100, 50, Arc2D.OPEN));
        g.draw(new Arc2D.Double(CX - 44, 58, 60, 50, 95, 30, Arc2D.OPEN));
        g.setClip(old);
        outline(hair, LINE);
        // eyebrows
        g.setColor(HAIR);
        g.setStroke(new BasicStroke(5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new QuadCurve2D.Double(CX - 36, 100, CX - 24, 92, CX - 12, 99));
        g.draw(new QuadCurve2D.Double(CX + 12, 99, CX + 24, 92, CX + 36, 100));
        // eyes
        for (int side = -1; side <= 1; side += 2) {
            double ex = CX + side * 24;
            Ellipse2D eye = new Ellipse2D.Double(ex - 11, 104, 22, 27);
            fill(eye, EYE_WHITE);
            outline(eye, 3f);
            g.setColor(PUPIL);
            g.fill(new Ellipse2D.Double(ex - 6 + side * 1.5, 112, 13, 15));
            g.setColor(Color.WHITE);
            g.fill(new Ellipse2D.Double(ex - 2 + side * 1.5, 114, 5, 5));
        }
        // cheeks
        g.setColor(new Color(CHEEK.getRed(), CHEEK.getGreen(), CHEEK.getBlue(), 110));
        g.fill(new Ellipse2D.Double(CX - 50, 134, 22, 13));
        g.fill(new Ellipse2D.Double(CX + 28, 134, 22, 13));
        // nose
        g.setColor(SKIN_SHADE);
        g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new QuadCurve2D.Double(CX - 4, 132, CX + 2, 142, CX + 6, 134));
        // open smile
        Path2D mouth = new Path2D.Double();
        mouth.moveTo(CX - 20, 148);
        mouth.quadTo(CX, 152, CX + 20, 148);
        mouth.quadTo(CX + 16, 170, CX, 170);
        mouth.quadTo(CX - 16, 170, CX - 20, 148);
        mouth.closePath();
        fill(mouth, MOUTH);
        Shape old2 = g.getClip();
        g.clip(mouth);
        g.setColor(TONGUE);
        g.fill(new Ellipse2D.Double(CX - 11, 159, 22, 16));
        g.setClip(old2);
        outline(mouth, 3f);
    }

    // ---------------------------------------------------------------- helpers
    private void fill(Shape s, Color c) {
        g.setColor(c);
        g.fill(s);
    }

    private void outline(Shape s, float width) {
        g.setColor(OUTLINE);
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(s);
    }

    /** A band of the given half width across the bone at distance d from the start. */
    private static Path2D bandAcross(int[] s, double ux, double uy, double d, double half, double reach) {
        double vx = -uy, vy = ux;
        double cx = s[0] + ux * d, cy = s[1] + uy * d;
        Path2D p = new Path2D.Double();
        p.moveTo(cx - ux * half + vx * reach, cy - uy * half + vy * reach);
        p.lineTo(cx + ux * half + vx * reach, cy + uy * half + vy * reach);
        p.lineTo(cx + ux * half - vx * reach, cy + uy * half - vy * reach);
        p.lineTo(cx - ux * half - vx * reach, cy - uy * half - vy * reach);
        p.closePath();
        return p;
    }

    /** Everything whose projection on the bone direction from s is below d. */
    private static Area halfPlaneBefore(int[] s, double ux, double uy, double d) {
        return new Area(bandAcross(s, ux, uy, d - 500, 500, 500));
    }

    static Area circle(int[] c, double r) {
        return new Area(new Ellipse2D.Double(c[0] - r, c[1] - r, 2 * r, 2 * r));
    }

    /** A tapered capsule: circles of radius ra at a and rb at b joined by their outer tangents. */
    static Area capsule(int[] a, double ra, int[] b, double rb) {
        double dx = b[0] - a[0], dy = b[1] - a[1];
        double d = Math.hypot(dx, dy);
        Area area = circle(a, ra);
        area.add(circle(b, rb));
        if (d > Math.abs(ra - rb)) {
            double ux = dx / d, uy = dy / d, vx = -uy, vy = ux;
            double sin = (ra - rb) / d, cos = Math.sqrt(1 - sin * sin);
            double n1x = vx * cos + ux * sin, n1y = vy * cos + uy * sin;
            double n2x = -vx * cos + ux * sin, n2y = -vy * cos + uy * sin;
            Path2D p = new Path2D.Double();
            p.moveTo(a[0] + ra * n1x, a[1] + ra * n1y);
            p.lineTo(b[0] + rb * n1x, b[1] + rb * n1y);
            p.lineTo(b[0] + rb * n2x, b[1] + rb * n2y);
            p.lineTo(a[0] + ra * n2x, a[1] + ra * n2y);
            p.closePath();
            area.add(new Area(p));
        }
        return area;

    }
}
