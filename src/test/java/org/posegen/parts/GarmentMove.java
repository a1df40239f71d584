package org.posegen.parts;

import java.awt.image.BufferedImage;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Map;

import org.posegen.mesh.CanvasMesh;
import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;

/**
 * What a leg move ({@link LegMove.Move}: the thighs turned, the shins riding along) does to a
 * garment drawn round both legs ({@link GarmentFigure}), as a user sees it in the posed render with parts:
 * <ul>
 * <li><b>gap</b>: in each row of the render from the hip joints' down to the crotch point (the middle
 * of the crotch line as either thigh carries it, less 2 px), the transparent pixels between the row's leftmost and
 * rightmost pixel of the garment's colour (a wedge up the middle of a skirt, culottes), as a share
 * of the garment's pixels in those rows;</li>
 * <li><b>stray</b>: pixels of the legs' colour below the crotch line between the thigh bones (its
 * lowest point as either thigh carries it, plus 3 px: the cloth between the legs may stretch above it) that lie more than 3 px from both legs' drawn shapes as their thighs carry them (a tongue of
 * trouser hanging between the legs), as a share of one leg's drawn area;</li>
 * <li><b>torn</b>: the most by which two pieces of the garment part, in pixels: of vertices of two
 * different leg parts at the same grid point between the hip joints' row and 2 px above the crotch
 * line, the largest distance apart once posed.</li>
 * </ul>
 * Colours match within {@link #TOLERANCE} per channel. Picture pixels, y down.
 */
final class GarmentMove {
    /** Largest difference per channel of a pixel of a colour. */
    static final int TOLERANCE = 40;

    record Result(double gap, double stray, double torn, BufferedImage posed) {
    }

    private GarmentMove() {
    }

    static Result measure(OffscreenRenderer r, GarmentFigure f, RiggedCharacter c, PartedCharacter pc, LegMove.Move m) {
        SkeletonData rig = c.rig();
        BoneData l = rig.bone(rig.indexOf("upper_leg_l")), rb = rig.bone(rig.indexOf("upper_leg_r"));
        Map<String, Double> angles = new LinkedHashMap<>();
        angles.put("upper_leg_l", LegMove.restAngle(l) + m.left());
        angles.put("upper_leg_r", LegMove.restAngle(rb) + m.right());
        c.applyPose(new Pose(m.name(), angles));
        BufferedImage posed = ArmRaise.render(r, c, pc);
        double torn = torn(f, pc);
        c.applyPose(new Pose("rest", Map.of("upper_leg_l", LegMove.restAngle(l), "upper_leg_r", LegMove.restAngle(rb))));
        pc.deform();
        double cx = (l.startX() + rb.startX()) / 2;
        double[] cl = LegMove.turned(cx, f.crotchY, l.startX(), l.startY(), m.left());
        double[] cr = LegMove.turned(cx, f.crotchY, rb.startX(), rb.startY(), m.right());
        int w = posed.getWidth(), h = posed.getHeight();
        int gap = 0, cloth = 0;
        for (int y = (int) Math.max(0, Math.min(l.startY(), rb.startY())); y < Math.min(h, Math.min(cl[1], cr[1]) - 2); y++) {
            int lo = -1, hi = -1, n = 0;
            for (int x = 0; x < w; x++) {
                if (is(posed.getRGB(x, y), f.garment)) {
                    lo = lo < 0 ? x : lo;
                    hi = x;
                    n++;
                }
            }
            cloth += n;
            for (int x = lo + 1; lo >= 0 && x < hi; x++) {
                gap += (posed.getRGB(x, y) >>> 24) < 128 ? 1 : 0;
            }
        }
        boolean[][] legs = new boolean[2][];
        int legArea = 0;
        BufferedImage pic = f.picture;
        for (int s = 0; s < 2; s++) {
            legs[s] = HangingArmFigure.mask(f.legs[s], pic.getWidth(), pic.getHeight());
            int a = 0;
            for (boolean b : legs[s]) {
                a += b ? 1 : 0;
            }
            legArea = Math.max(legArea, a);
        }
        BoneData[] thighs = {l, rb};
        double[] turns = {m.left(), m.right()};
        int stray = 0;
        double low = 0; // the lowest the crotch line between the thigh bones goes as either thigh carries it
        for (double x = Math.min(l.startX(), rb.startX()); x <= Math.max(l.startX(), rb.startX()); x++) {
            low = Math.max(low, Math.max(LegMove.turned(x, f.crotchY, l.startX(), l.startY(), m.left())[1],
                    LegMove.turned(x, f.crotchY, rb.startX(), rb.startY(), m.right())[1]));
        }
        for (int y = (int) Math.max(0, Math.ceil(low + 3)); y < h; y++) {
            for (int x = 0; x < w; x++) {
                if (!is(posed.getRGB(x, y), f.legColour) || near(legs, thighs, turns, pic.getWidth(), pic.getHeight(), x + 0.5, y + 0.5)) {
                    continue;
                }
                stray++;
            }
        }
        return new Result(cloth == 0 ? 0 : (double) gap / cloth, (double) stray / legArea, torn, posed);
    }

    /** Whether (x, y) of the posed render lies within 3 px of a leg's drawn shape as its thigh carries it. */
    private static boolean near(boolean[][] legs, BoneData[] thighs, double[] turns, int w, int h, double x, double y) {
        for (int s = 0; s < 2; s++) {
            double[] back = LegMove.turned(x, y, thighs[s].startX(), thighs[s].startY(), -turns[s]);
            for (int dy = -3; dy <= 3; dy++) {
                for (int dx = -3; dx <= 3; dx++) {
                    int px = (int) Math.floor(back[0]) + dx, py = (int) Math.floor(back[1]) + dy;
                    if (px >= 0 && py >= 0 && px < w && py < h && legs[s][py * w + px]) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /** The posed distance between vertices of two leg parts at one grid point within the garment (see the class comment). */
    private static double torn(GarmentFigure f, PartedCharacter pc) {
        PartGroups g = pc.map().groups();
        SkeletonData rig = g.rig();
        int[] parts = {g.partOf(rig.indexOf("upper_leg_l")), g.partOf(rig.indexOf("upper_leg_r")),
            g.partOf(rig.indexOf("lower_leg_l")), g.partOf(rig.indexOf("lower_leg_r"))};
        double top = rig.bone(rig.indexOf("upper_leg_l")).startY();
        Map<Integer, float[]> first = new HashMap<>();
        double worst = 0;
        for (int p : parts) {
            CanvasMesh m = pc.mesh(p);
            float[] rest = m.restPositions(), pos = pc.positions(p);
            Map<Integer, float[]> mine = new HashMap<>();
            for (int v = 0; v < m.vertexCount(); v++) {
                if (rest[2 * v + 1] < top || rest[2 * v + 1] > f.crotchY - 2) {
                    continue;
                }
                int gi = m.gridIndex()[v];
                float[] other = first.get(gi);
                if (other != null) {
                    worst = Math.max(worst, Math.hypot(other[0] - pos[2 * v], other[1] - pos[2 * v + 1]));
                }
                mine.put(gi, new float[]{pos[2 * v], pos[2 * v + 1]});
            }
            mine.forEach(first::putIfAbsent);
        }
        return worst;
    }

    private static boolean is(int argb, int rgb) {
        return (argb >>> 24) >= 128 && Math.abs(((argb >> 16) & 0xFF) - ((rgb >> 16) & 0xFF)) <= TOLERANCE
                && Math.abs(((argb >> 8) & 0xFF) - ((rgb >> 8) & 0xFF)) <= TOLERANCE && Math.abs((argb & 0xFF) - (rgb & 0xFF)) <= TOLERANCE;
    }
}
