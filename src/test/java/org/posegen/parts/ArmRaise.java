package org.posegen.parts;

import java.awt.image.BufferedImage;
import java.util.Map;

import org.posegen.render.OffscreenRenderer;
import org.posegen.render.PartsRender;
import org.posegen.skinning.BindSettings;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;

/**
 * The measurement of the issue: raise the right arm of a figure whose arm hangs over the torso and
 * count what the move tears. Stray pixels: opaque in the posed render, outside the rest silhouette
 * (grown by 1 px) and outside the arm at its posed place (the true arm turned rigidly about the
 * shoulder, grown by 2 px), as a share of the arm's area. Torso unchanged: mean difference (0..255,
 * premultiplied RGBA) between posed and rest render over the torso's visible pixels farther than
 * 0.3 torso heights from the shoulder and off the arm's rest and posed places. Covered: of the torso
 * pixels the arm covered at rest and no longer covers, the share opaque after the move, and their
 * mean largest-channel difference from the torso drawn alone. Torn ({@link #torn}): of the pixels
 * of what did not move (everything opaque but the raised arm), off the arm's rest and posed places
 * (each grown by {@link #TORN_MARGIN} px), the ones transparent after the move, as a share of the
 * arm's area (the same yardstick as stray: a hole the moving arm leaves in the body, which stray
 * does not count because nothing is opaque there).
 */
final class ArmRaise {
    record Result(double strayShare, double torsoDiff, double coveredOpaque, double coveredColourDiff, double torn,
                  BufferedImage rest, BufferedImage posed) {
    }

    private ArmRaise() {
    }

    static BufferedImage render(OffscreenRenderer r, RiggedCharacter c, PartedCharacter pc) {
        if (pc != null) {
            pc.deform();
            return PartsRender.render(r, pc, null, 1);
        }
        r.setTriangleOrder(c.triangleOrder());
        return r.render(c.mesh(), c.positions(), c.picture(), null, 1, null);
    }

    /** Stray and torn shares of {@link #raise}, each over the arm's area. */
    record Raise(double stray, double torn) {
    }

    /**
     * Raises the right upper arm of {@code c} (parted by {@code pc}, or one mesh when null) from its
     * own rest angle to {@code angle} (degrees counter-clockwise, 270 = hanging) and measures the
     * posed render against {@code arm}, the true right arm in the picture's pixels: stray as in the
     * class comment (the arm turned about the upper arm bone's start) and {@link #torn} (what did not
     * move: the picture's opaque pixels off the arm).
     */
    static Raise raise(OffscreenRenderer r, RiggedCharacter c, PartedCharacter pc, boolean[] arm, double angle) {
        org.posegen.skeleton.BoneData upper = c.rig().bone(c.rig().indexOf("upper_arm_r"));
        double restAngle = Math.toDegrees(Math.atan2(-(upper.endY() - upper.startY()), upper.endX() - upper.startX()));
        c.applyPose(new Pose("raise", Map.of("upper_arm_r", angle)));
        BufferedImage posed = render(r, c, pc);
        BufferedImage picture = c.picture();
        int w = picture.getWidth(), h = picture.getHeight();
        boolean[] armTurned = turned(arm, w, h, upper.startX(), upper.startY(), 270 + angle - restAngle);
        boolean[] armPosed = dilate(armTurned, w, h, 2);
        boolean[] sil = new boolean[w * h], still = new boolean[w * h];
        int area = 0, stray = 0;
        for (int i = 0; i < w * h; i++) {
            sil[i] = (picture.getRGB(i % w, i / w) >>> 24) >= 128;
            still[i] = sil[i] && !arm[i];
            area += arm[i] ? 1 : 0;
        }
        sil = dilate(sil, w, h, 1);
        for (int i = 0; i < w * h; i++) {
            stray += (posed.getRGB(i % w, i / w) >>> 24) >= 128 && !sil[i] && !armPosed[i] ? 1 : 0;
        }
        return new Raise((double) stray / area, torn(still, arm, armTurned, posed));
    }

    static Result measure(OffscreenRenderer r, HangingArmFigure f, BindSettings settings, boolean parts, double angle) {
        RiggedCharacter c = RiggedCharacter.bind(f.picture, f.rig, settings);
        PartedCharacter pc = parts ? PartedCharacter.of(c) : null;
        BufferedImage rest = render(r, c, pc);
        c.applyPose(new Pose("raise", Map.of("upper_arm_r", angle)));
        BufferedImage posed = render(r, c, pc);
        int w = f.width, h = f.height;
        boolean[] armPosed = dilate(turned(f.armR, w, h, f.shoulderX, f.shoulderY, angle), w, h, 2);
        boolean[] armRest = dilate(f.armR, w, h, 2);
        boolean[] sil = new boolean[w * h];
        for (int i = 0; i < sil.length; i++) {
            sil[i] = (f.picture.getRGB(i % w, i / w) >>> 24) >= 128;
        }
        sil = dilate(sil, w, h, 1);
        int armArea = 0, stray = 0;
        double torsoSum = 0;
        int torsoCount = 0, covered = 0, coveredOpaque = 0;
        double colourSum = 0;
        double torsoHeight = 140;
        for (int i = 0; i < w * h; i++) {
            int x = i % w, y = i / w;
            armArea += f.armR[i] ? 1 : 0;
            int p = posed.getRGB(x, y), q = rest.getRGB(x, y);
            boolean opaque = (p >>> 24) >= 128;
            if (opaque && !sil[i] && !armPosed[i]) {
                stray++;
            }
            if (f.torso[i] && !armRest[i] && !armPosed[i] && !leftArm(f, x)
                    && Math.hypot(x + 0.5 - f.shoulderX, y + 0.5 - f.shoulderY) > 0.3 * torsoHeight) {
                torsoSum += premultipliedDiff(p, q);
                torsoCount++;
            }
            if (f.torso[i] && f.armR[i] && !armPosed[i] && (f.picture.getRGB(x, y) >>> 24) == 255) {
                covered++;
                if (opaque) {
                    coveredOpaque++;
                    colourSum += maxChannelDiff(p, f.torsoAlone.getRGB(x, y));
                }
            }
        }
        boolean[] still = new boolean[w * h];
        for (int i = 0; i < still.length; i++) {
            still[i] = (f.picture.getRGB(i % w, i / w) >>> 24) >= 128 && !f.armR[i];
        }
        return new Result((double) stray / armArea, torsoSum / torsoCount, (double) coveredOpaque / covered,
                coveredOpaque == 0 ? 255 : colourSum / coveredOpaque,
                torn(still, f.armR, turned(f.armR, w, h, f.shoulderX, f.shoulderY, angle), posed), rest, posed);
    }

    /** The arm's rest and posed places are grown by this many pixels before {@link #torn} counts holes. */
    static final int TORN_MARGIN = 3;

    /**
     * The torn share of the class comment: pixels of {@code still} (what did not move) outside the
     * arm at rest and at its posed place (each grown by {@link #TORN_MARGIN}) that are transparent
     * (alpha below 128) in {@code posed}, over the arm's area. Masks are per pixel of the render.
     */
    static double torn(boolean[] still, boolean[] arm, boolean[] armPosed, BufferedImage posed) {
        boolean[] holes = tornPixels(still, arm, armPosed, posed);
        int area = 0, count = 0;
        for (int i = 0; i < holes.length; i++) {
            area += arm[i] ? 1 : 0;
            count += holes[i] ? 1 : 0;
        }
        return (double) count / area;
    }

    /** Where {@link #torn} counts a hole (for pictures of it): same masks, true per torn pixel. */
    static boolean[] tornPixels(boolean[] still, boolean[] arm, boolean[] armPosed, BufferedImage posed) {
        int w = posed.getWidth(), h = posed.getHeight();
        boolean[] rest = dilate(arm, w, h, TORN_MARGIN), moved = dilate(armPosed, w, h, TORN_MARGIN);
        boolean[] out = new boolean[w * h];
        for (int i = 0; i < w * h; i++) {
            out[i] = still[i] && !rest[i] && !moved[i] && (posed.getRGB(i % w, i / w) >>> 24) < 128;
        }
        return out;
    }

    /** The left arm hangs on the other side of the figure's centre; the torso there is not what moved. */
    private static boolean leftArm(HangingArmFigure f, int x) {
        return x < f.width / 2;
    }

    static boolean[] turned(boolean[] mask, int w, int h, double jx, double jy, double angleDeg) {
        double t = Math.toRadians(angleDeg);
        double phi = Math.atan2(-Math.sin(t), Math.cos(t)) - Math.atan2(1, 0); // from hanging (0, 1) to the pose
        double c = Math.cos(-phi), s = Math.sin(-phi);
        boolean[] out = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double dx = x + 0.5 - jx, dy = y + 0.5 - jy;
                int rx = (int) Math.floor(jx + c * dx - s * dy), ry = (int) Math.floor(jy + s * dx + c * dy);
                out[y * w + x] = rx >= 0 && ry >= 0 && rx < w && ry < h && mask[ry * w + rx];
            }
        }
        return out;
    }

    static boolean[] dilate(boolean[] m, int w, int h, int r) {
        boolean[] out = new boolean[m.length];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                if (!m[y * w + x]) {
                    continue;
                }
                for (int dy = -r; dy <= r; dy++) {
                    for (int dx = -r; dx <= r; dx++) {
                        int xx = x + dx, yy = y + dy;
                        if (xx >= 0 && yy >= 0 && xx < w && yy < h) {
                            out[yy * w + xx] = true;
                        }
                    }
                }
            }
        }
        return out;
    }

    static double premultipliedDiff(int p, int q) {
        double ap = (p >>> 24) / 255.0, aq = (q >>> 24) / 255.0;
        double d = Math.abs((p >>> 24) - (q >>> 24));
        for (int s = 0; s < 24; s += 8) {
            d += Math.abs(ap * ((p >> s) & 255) - aq * ((q >> s) & 255));
        }
        return d / 4;
    }

    static int maxChannelDiff(int p, int q) {
        int m = 0;
        for (int s = 0; s < 24; s += 8) {
            m = Math.max(m, Math.abs(((p >> s) & 255) - ((q >> s) & 255)));
        }
        return m;
    }
}
