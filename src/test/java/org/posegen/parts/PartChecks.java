package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.BitSet;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Map;

import javax.imageio.ImageIO;

import org.posegen.io.PartMapIO;
import org.posegen.io.PictureIO;
import org.posegen.io.ProjectIO;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;

/**
 * Issue 12's structural properties of a part map and a parted character, each one assertion method
 * that works on any figure and any rig (one part per bone chain): used by {@link PartStructureTest} on
 * every figure the project ships. Pixels and lengths in picture pixels; angles in degrees.
 */
final class PartChecks {
    private PartChecks() {
    }

    /**
     * Every pixel with alpha above 0 is in exactly one part, every transparent one in none; every part
     * has pixels, and its pixels are one 8-connected piece or pieces joined through what the part
     * continues under the parts in front of it (a forearm laid across the body leaves the torso's
     * visible pixels in two pieces, joined under the arm).
     */
    static void coversEveryOpaquePixelOnceInConnectedParts(RiggedCharacter c, PartedCharacter pc) {
        PartMap map = pc.map();
        int w = map.width();
        int[] argb = c.picture().getRGB(0, 0, w, map.height(), null, 0, w);
        for (int i = 0; i < argb.length; i++) {
            int l = map.labels()[i];
            if ((argb[i] >>> 24) == 0 ? l != PartMap.NONE : l < 0 || l >= map.partCount()) {
                assertEquals((argb[i] >>> 24) == 0 ? "no part" : "a part", "part " + l, "pixel " + i % w + "," + i / w);
            }
        }
        int[] areas = map.areas();
        for (int p = 0; p < map.partCount(); p++) {
            assertTrue(areas[p] > 0, map.groups().name(p) + " is empty");
            boolean[] layer = new boolean[map.labels().length];
            for (int i = 0; i < layer.length; i++) {
                layer[i] = map.labels()[i] == p;
            }
            PartLayers layers = pc.layers();
            BitSet hidden = layers.hidden(p);
            for (int i = hidden.nextSetBit(0); i >= 0; i = hidden.nextSetBit(i + 1)) { // box pixels, see PartLayers.hidden
                layer[(layers.boxY(p) + i / layers.boxWidth(p)) * w + layers.boxX(p) + i % layers.boxWidth(p)] = true;
            }
            int pieces = components(layer, map.width(), map.height(), map.labels(), p);
            assertEquals(1, pieces, map.groups().name(p) + " is in " + pieces + " pieces (" + components(map, p)
                    + " without what it continues under the parts in front)");
        }
    }

    /**
     * Left and right never swapped: every part of a side (a first bone named ..._l or ..._r with a
     * twin of the other side) has its pixels' centre nearer its own bones than its twin's.
     */
    static void leftAndRightAreNeverSwapped(PartMap map) {
        PartGroups g = map.groups();
        java.util.List<String> swapped = PartSides.swapped(map.labels(), map.width(), g);
        assertTrue(swapped.isEmpty(), "parts nearer their twin's bones than their own: " + swapped);
        int checked = PartSides.sided(g).size();
        assertTrue(checked >= 2 || !hasSides(g.rig()), "parts of a side checked: " + checked);
    }

    /**
     * The cut never opens a joint: with every bone turned {@link #TURN} degrees off its rest angle
     * (alternately up and down), each vertex of a part within its joint's blend band lies exactly where
     * the parent part's vertex of the same grid point lies. Leaves the character posed.
     */
    static void jointsStayClosedInTheirBlendBands(RiggedCharacter c, PartedCharacter pc) {
        c.applyPose(everyBoneTurned(c.rig()));
        pc.deform();
        PartGroups g = pc.map().groups();
        int checked = 0;
        StringBuilder open = new StringBuilder();
        for (int q = 1; q < pc.partCount(); q++) {
            int p = g.parentPart(q);
            double r = pc.map().bandRadius(q);
            double[] j = g.joint(q);
            Map<Integer, Integer> parentVertex = byGrid(pc.mesh(p));
            CanvasMesh mq = pc.mesh(q);
            float[] rest = mq.restPositions(), pos = pc.positions(q), ppos = pc.positions(p);
            for (int v = 0; v < mq.vertexCount(); v++) {
                if (Math.hypot(rest[2 * v] - j[0], rest[2 * v + 1] - j[1]) > r) {
                    continue;
                }
                Integer u = parentVertex.get(mq.gridIndex()[v]);
                if (u == null) {
                    continue;
                }
                checked++;
                double gap = Math.hypot(ppos[2 * u] - pos[2 * v], ppos[2 * u + 1] - pos[2 * v + 1]);
                if (gap > 1e-3) {
                    open.append(open.length() == 0 ? "" : ", ").append(g.name(q)).append(" at ").append(Math.round(rest[2 * v]))
                            .append(',').append(Math.round(rest[2 * v + 1])).append(String.format(java.util.Locale.ROOT, " by %.1f px", gap));
                }
            }
        }
        assertTrue(checked > 20, "vertices shared across joints: " + checked);
        assertTrue(open.length() == 0, "joints open within their blend bands (of " + checked + " shared vertices): " + open);
    }

    /** How far {@link #jointsStayClosedInTheirBlendBands} turns each bone. */
    static final double TURN = 25;

    /** Every bone but the root turned {@link #TURN} degrees off its rest angle, counter-clockwise and clockwise by turns. */
    static Pose everyBoneTurned(SkeletonData rig) {
        Map<String, Double> angles = new LinkedHashMap<>();
        for (int b = 0; b < rig.boneCount(); b++) {
            BoneData d = rig.bone(b);
            if (d.parent() >= 0) {
                double rest = Math.toDegrees(Math.atan2(-(d.endY() - d.startY()), d.endX() - d.startX()));
                angles.put(d.name(), rest + (b % 2 == 0 ? TURN : -TURN));
            }
        }
        return new Pose("every bone turned", angles);
    }

    /**
     * Inpainted pixels never leave the lower part's silhouette: a part's filled pixels lie under a part
     * drawn in front of it, where the picture is fully opaque, its own pixels keep the picture's
     * colours, and it shows nothing elsewhere. Some pixels are filled.
     */
    static void inpaintedPixelsStayInTheLowerPartsSilhouette(RiggedCharacter c, PartedCharacter pc) {
        PartMap map = pc.map();
        int w = map.width(), h = map.height();
        int[] argb = c.picture().getRGB(0, 0, w, h, null, 0, w);
        short[] label = map.labels();
        int maxAlpha = 0;
        for (int a : argb) {
            maxAlpha = Math.max(maxAlpha, a >>> 24);
        }
        long hiddenTotal = 0;
        PartLayers layers = pc.layers();
        for (int p = 0; p < pc.partCount(); p++) {
            hiddenTotal += layers.hidden(p).cardinality();
            int rank = map.groups().drawRank(p);
            for (int i = 0; i < argb.length; i++) {
                int x = i % w, y = i / w, own = label[i], pa = argb[i] >>> 24, texel = layers.pixel(p, x, y);
                if (layers.isHidden(p, x, y)) {
                    assertTrue(own >= 0 && own != p && map.groups().drawRank(own) > rank,
                            "part " + p + " fills " + x + "," + y + " which is not under a part in front of it");
                    assertEquals(maxAlpha, pa, "fill at a pixel the picture does not show fully opaque");
                    assertEquals(pa, texel >>> 24);
                } else if (own == p) {
                    assertEquals(argb[i], texel, "own pixel changed");
                } else if ((texel >>> 24) != 0) {
                    assertEquals(0, texel >>> 24, "part " + p + " shows " + x + "," + y + " outside its silhouette");
                }
            }
        }
        assertTrue(hiddenTotal > 0, "no part lies under another");
    }

    /** The rest pose with parts, rendered, differs from the picture by less than 1 level (0..255) on average over the picture. */
    static void theRestPoseReproducesThePicture(OffscreenRenderer r, RiggedCharacter c, PartedCharacter pc) {
        c.setToRest();
        double mean = meanDifference(c.picture(), ArmRaise.render(r, c, pc));
        assertTrue(mean < 1, "mean difference at rest " + mean);
    }

    /** Mean {@link ArmRaise#premultipliedDiff} of two pictures of the same size, over all pixels. */
    static double meanDifference(BufferedImage a, BufferedImage b) {
        double sum = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                sum += ArmRaise.premultipliedDiff(a.getRGB(x, y), b.getRGB(x, y));
            }
        }
        return sum / ((double) a.getWidth() * a.getHeight());
    }

    /** The one-canvas render of {@link #everyBoneTurned} (no parts), and the one canvas's positions in it. */
    record PlainRender(BufferedImage picture, float[] positions) {
        static PlainRender of(OffscreenRenderer r, RiggedCharacter c) {
            c.applyPose(everyBoneTurned(c.rig()));
            return new PlainRender(ArmRaise.render(r, c, null), c.positions().clone());
        }
    }

    /**
     * With the parts off everything is as without them: the one-canvas render of a pose is the same,
     * pixel for pixel, as {@code before} (made before the parts were cut) after the parts were cut and
     * deformed in that pose. Leaves the character posed.
     */
    static void partsOffRenderAsBefore(OffscreenRenderer r, RiggedCharacter c, PartedCharacter pc, PlainRender before) {
        PlainRender after = PlainRender.of(r, c);
        pc.deform();
        assertArrayEquals(before.positions(), after.positions(), "cutting the parts moved the one canvas");
        assertArrayEquals(before.positions(), c.positions(), "deforming the parts moved the one canvas");
        BufferedImage a = before.picture(), b = after.picture();
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                assertEquals(a.getRGB(x, y), b.getRGB(x, y), "the one-canvas render changed at " + x + "," + y);
            }
        }
    }

    /**
     * A project with parts saves and reopens the same: the picture, the rig, the skinning settings
     * and a hand-edited part map (a brush dab at each part's joint giving it to the part drawn last)
     * written as a project file in {@code dir} and read back.
     */
    static void aProjectWithPartsReopensTheSame(RiggedCharacter c, PartMap map, Path dir) throws Exception {
        short[] edited = map.labels().clone();
        int front = map.groups().drawOrder()[map.partCount() - 1];
        for (int p = 1; p < map.partCount(); p++) {
            double[] j = map.groups().joint(p);
            PartBrush.dab(edited, map.width(), map.height(), j[0], j[1], 4, front);
        }
        Path picture = dir.resolve("figure.png"), file = dir.resolve("figure.posegen");
        ImageIO.write(c.picture(), "png", picture.toFile());
        ProjectIO.write(file, new ProjectIO.Project(picture, c.rig(), c.settings(), new Pose("rest", Map.of()), null, null, true,
                PartMapIO.toJson(map.width(), map.height(), map.groups().names(), edited)));
        ProjectIO.Project back = ProjectIO.read(file);
        assertTrue(back.parts(), "parts on");
        BufferedImage pic = PictureIO.read(back.picture());
        int w = pic.getWidth(), h = pic.getHeight();
        assertArrayEquals(c.picture().getRGB(0, 0, w, h, null, 0, w), pic.getRGB(0, 0, w, h, null, 0, w), "the picture");
        assertSameRig(c.rig(), back.rig());
        assertEquals(c.settings(), back.settings(), "the skinning settings");
        short[] labels = PartMapIO.labels(file, back.partMap(), PartGroups.of(back.rig()).names(), pic);
        assertArrayEquals(edited, labels, "the part map reopens pixel for pixel");
        assertArrayEquals(edited, map.relabelled(labels).labels());
    }

    /** Rig files keep joints to 1/1000 px: the same bones, names, parents, orders and reach, each joint within half of that. */
    static void assertSameRig(SkeletonData a, SkeletonData b) {
        assertEquals(a.boneCount(), b.boneCount(), "bones");
        for (int i = 0; i < a.boneCount(); i++) {
            BoneData x = a.bone(i), y = b.bone(i);
            assertEquals(x.withPositions(0, 0, 0, 0), y.withPositions(0, 0, 0, 0), "bone " + i);
            double[] p = {x.startX(), x.startY(), x.endX(), x.endY()}, q = {y.startX(), y.startY(), y.endX(), y.endY()};
            assertArrayEquals(p, q, 0.0005 + 1e-9, "bone " + x.name());
        }
    }

    /** Number of 8-connected pieces of part p's pixels. */
    static int components(PartMap map, int p) {
        boolean[] in = new boolean[map.labels().length];
        for (int i = 0; i < in.length; i++) {
            in[i] = map.labels()[i] == p;
        }
        return components(in, map.width(), map.height(), map.labels(), p);
    }

    /** Number of 8-connected pieces of the true pixels of a w x h mask that hold a pixel labelled p. */
    static int components(boolean[] in, int w, int h, short[] labels, int p) {
        boolean[] seen = new boolean[w * h];
        int[] queue = new int[w * h];
        int count = 0;
        for (int s = 0; s < in.length; s++) {
            if (!in[s] || seen[s]) {
                continue;
            }
            boolean labelled = false;
            int head = 0, tail = 0;
            seen[s] = true;
            queue[tail++] = s;
            while (head < tail) {
                int u = queue[head++];
                labelled |= labels[u] == p;
                int ux = u % w, uy = u / w;
                for (int y = Math.max(0, uy - 1); y <= Math.min(h - 1, uy + 1); y++) {
                    for (int x = Math.max(0, ux - 1); x <= Math.min(w - 1, ux + 1); x++) {
                        int v = y * w + x;
                        if (in[v] && !seen[v]) {
                            seen[v] = true;
                            queue[tail++] = v;
                        }
                    }
                }
            }
            count += labelled ? 1 : 0;
        }
        return count;
    }

    private static boolean hasSides(SkeletonData rig) {
        for (BoneData b : rig.bones()) {
            if (b.name().endsWith("_l") || b.name().endsWith("_r")) {
                return true;
            }
        }
        return false;
    }

    /** The shortest distance from (x, y) to the segments of the given bones. */
    private static Map<Integer, Integer> byGrid(CanvasMesh m) {
        Map<Integer, Integer> out = new HashMap<>();
        for (int v = 0; v < m.vertexCount(); v++) {
            out.put(m.gridIndex()[v], v);
        }
        return out;
    }
}
