package org.posegen.parts;

import java.awt.image.BufferedImage;
import java.util.LinkedHashMap;
import java.util.Map;

import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;

/**
 * What a leg move opens in the body near the hips. The thighs (upper_leg_l, upper_leg_r) turn by a
 * {@link Move}'s angles from their rest directions, the shins riding along, and the posed render
 * (with parts) is compared with where the body is expected: the rest silhouette in the rows from a
 * quarter thigh length above the hip joints down to the crotch line or a quarter thigh length below
 * the joints, whichever is higher (the hips' outline, not the thighs'), plus (for a move that keeps the
 * thighs below the hips) the quadrilateral between the hip joints and the crotch point as each thigh
 * carries it (the cloth between the legs). The crotch line is the top of the background between
 * the legs in the rest picture: the highest transparent pixel below the hip joints in the middle four
 * fifths between them (at the hem for a skirt), the knees' height where the legs touch all the way.
 * Gap: expected pixels the posed render leaves transparent (alpha below half), as a share of the
 * expected pixels. Picture pixels, y down.
 */
final class LegMove {
    /** A leg move: the thighs' turns from rest in degrees (counter-clockwise on screen), and whether the region between the legs is expected body. */
    record Move(String name, double left, double right, boolean between) {
    }

    /** Both thighs spread as in {@code poses/cheer.json}; a stride as in {@code walk}; one thigh turned inward; one thigh up as in {@code sit}. */
    static final Move[] MOVES = {
        new Move("spread", -12, 12, true),
        new Move("stride", -22, 20, true),
        new Move("cross", 20, 0, true),
        new Move("sit", -87, 0, false),
    };

    record Result(double gapShare, int gap, int expected, BufferedImage posed, boolean[] gapMask) {
    }

    private LegMove() {
    }

    static Result measure(OffscreenRenderer r, RiggedCharacter c, PartedCharacter pc, Move m) {
        return measure(r, c, pc, m, Double.NaN);
    }

    /**
     * The same with the crotch line at row {@code drawnCrotchY} where the drawing shows where the legs
     * part above the top of the background between them (NaN: that top): legs drawn touching below
     * the crotch with a line between them part from the line's top, and what opens between them
     * below it is not body.
     */
    static Result measure(OffscreenRenderer r, RiggedCharacter c, PartedCharacter pc, Move m, double drawnCrotchY) {
        SkeletonData rig = c.rig();
        BoneData l = rig.bone(rig.indexOf("upper_leg_l")), rb = rig.bone(rig.indexOf("upper_leg_r"));
        BufferedImage pic = c.picture();
        int w = pic.getWidth(), h = pic.getHeight();
        boolean[] sil = new boolean[w * h];
        for (int i = 0; i < sil.length; i++) {
            sil[i] = (pic.getRGB(i % w, i / w) >>> 24) >= 128;
        }
        double crotchY = Double.isNaN(drawnCrotchY) ? crotchY(sil, w, h, l, rb) : Math.min(drawnCrotchY, crotchY(sil, w, h, l, rb));
        double thigh = (Math.hypot(l.endX() - l.startX(), l.endY() - l.startY()) + Math.hypot(rb.endX() - rb.startX(), rb.endY() - rb.startY())) / 2;
        double top = Math.min(l.startY(), rb.startY()) - thigh / 4;
        boolean[] expected = new boolean[w * h];
        double bottom = Math.min(crotchY, Math.max(l.startY(), rb.startY()) + thigh / 4);
        for (int y = Math.max(0, (int) Math.floor(top)); y < Math.min(h, (int) Math.ceil(bottom)); y++) {
            for (int x = 0; x < w; x++) {
                expected[y * w + x] = sil[y * w + x];
            }
        }
        if (m.between()) {
            double cx = (l.startX() + rb.startX()) / 2;
            double[] cl = turned(cx, crotchY, l.startX(), l.startY(), m.left()), cr = turned(cx, crotchY, rb.startX(), rb.startY(), m.right());
            double[][] quad = {{l.startX(), l.startY()}, cl, cr, {rb.startX(), rb.startY()}};
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    expected[y * w + x] |= Crotch.inside(quad, x + 0.5, y + 0.5);
                }
            }
        }
        BufferedImage rest = ArmRaise.render(r, c, pc);
        Map<String, Double> angles = new LinkedHashMap<>();
        angles.put("upper_leg_l", restAngle(l) + m.left());
        angles.put("upper_leg_r", restAngle(rb) + m.right());
        c.applyPose(new Pose(m.name(), angles));
        BufferedImage posed = ArmRaise.render(r, c, pc);
        c.applyPose(new Pose("rest", Map.of("upper_leg_l", restAngle(l), "upper_leg_r", restAngle(rb))));
        if (pc != null) {
            pc.deform();
        }
        int gap = 0, count = 0;
        boolean[] mask = new boolean[w * h];
        for (int i = 0; i < w * h; i++) {
            if (expected[i] && (i % w) < rest.getWidth()) {
                count++;
                if ((posed.getRGB(i % w, i / w) >>> 24) < 128) {
                    gap++;
                    mask[i] = true;
                }
            }
        }
        return new Result(count == 0 ? 0 : (double) gap / count, gap, count, posed, mask);
    }

    /** The top of the background between the legs (see the class comment). */
    static double crotchY(boolean[] sil, int w, int h, BoneData l, BoneData r) {
        double y0 = Math.max(l.startY(), r.startY()), knee = (l.endY() + r.endY()) / 2;
        double best = knee;
        int xa = (int) Math.round(l.startX() + 0.1 * (r.startX() - l.startX())), xb = (int) Math.round(l.startX() + 0.9 * (r.startX() - l.startX()));
        for (int x = Math.max(0, Math.min(xa, xb)); x <= Math.min(w - 1, Math.max(xa, xb)); x++) {
            for (int y = (int) Math.ceil(y0); y < Math.min(h, best); y++) {
                if (!sil[y * w + x]) {
                    best = y;
                    break;
                }
            }
        }
        return best;
    }

    static double restAngle(BoneData b) {
        return Math.toDegrees(Math.atan2(-(b.endY() - b.startY()), b.endX() - b.startX()));
    }

    /** (x, y) turned about (jx, jy) by {@code deg} counter-clockwise on screen (y down). */
    static double[] turned(double x, double y, double jx, double jy, double deg) {
        double t = Math.toRadians(-deg), c = Math.cos(t), s = Math.sin(t);
        double dx = x - jx, dy = y - jy;
        return new double[]{jx + c * dx - s * dy, jy + s * dx + c * dy};
    }
}
