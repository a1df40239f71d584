package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.HashMap;
import java.util.Map;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.mesh.CanvasMesh;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;

/** Part meshes, their skinning and their textures, without rendering. */
class PartedCharacterTest {
    static RiggedCharacter character(int variant) {
        return variant < 0 ? PartMapTest.defaultCharacter() : PartMapTest.figure(HangingArmFigure.draw(variant));
    }

    static Pose raiseRightArm(RiggedCharacter c, double angle) {
        return new Pose("raise", Map.of("upper_arm_r", angle, "lower_arm_l", 200.0, "upper_leg_l", 250.0));
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 0, 2})
    void theCutNeverRunsThroughAJointsBlendBand(int variant) {
        RiggedCharacter c = character(variant);
        PartedCharacter pc = PartedCharacter.of(c);
        c.applyPose(raiseRightArm(c, variant < 0 ? 60 : 330));
        pc.deform();
        PartGroups g = pc.map().groups();
        int checked = 0;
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
                assertEquals(ppos[2 * u], pos[2 * v], 1e-3, g.name(q) + " opens at its joint, vertex " + v);
                assertEquals(ppos[2 * u + 1], pos[2 * v + 1], 1e-3, g.name(q) + " opens at its joint, vertex " + v);
            }
        }
        assertTrue(checked > 20, "vertices shared across joints: " + checked);
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 0, 1, 2})
    void raisingTheArmDoesNotMoveTheTorsoAwayFromTheShoulder(int variant) {
        RiggedCharacter c = character(variant);
        PartedCharacter pc = PartedCharacter.of(c);
        PartGroups g = pc.map().groups();
        int arm = g.partOf(c.rig().indexOf("upper_arm_r"));
        double r = pc.map().bandRadius(arm);
        double[] j = g.joint(arm);
        c.applyPose(new Pose("raise", Map.of("upper_arm_r", variant < 0 ? 60.0 : 330.0)));
        pc.deform();
        CanvasMesh torso = pc.mesh(0);
        float[] rest = torso.restPositions(), pos = pc.positions(0);
        int far = 0;
        for (int v = 0; v < torso.vertexCount(); v++) {
            if (Math.hypot(rest[2 * v] - j[0], rest[2 * v + 1] - j[1]) >= 2 * r) {
                far++;
                assertEquals(rest[2 * v], pos[2 * v], 1e-3, "torso vertex " + v + " moved");
                assertEquals(rest[2 * v + 1], pos[2 * v + 1], 1e-3, "torso vertex " + v + " moved");
            }
        }
        assertTrue(far > 100);
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, 0, 1, 2})
    void inpaintedPixelsNeverLeaveTheLowerPartsSilhouette(int variant) {
        RiggedCharacter c = character(variant);
        PartedCharacter pc = PartedCharacter.of(c);
        PartMap map = pc.map();
        BufferedImage pic = c.picture();
        int w = map.width();
        int maxAlpha = 0;
        for (int y = 0; y < map.height(); y++) {
            for (int x = 0; x < w; x++) {
                maxAlpha = Math.max(maxAlpha, pic.getRGB(x, y) >>> 24);
            }
        }
        long hiddenTotal = 0;
        PartLayers layers = pc.layers();
        for (int p = 0; p < pc.partCount(); p++) {
            hiddenTotal += layers.hidden(p).cardinality();
            for (int i = 0; i < w * map.height(); i++) {
                int x = i % w, y = i / w;
                int own = map.partAt(x, y);
                int pa = pic.getRGB(x, y) >>> 24;
                int texel = layers.pixel(p, x, y);
                if (layers.isHidden(p, x, y)) {
                    assertTrue(own >= 0 && own != p && map.groups().drawRank(own) > map.groups().drawRank(p),
                            "part " + p + " fills " + x + "," + y + " which is not under a part in front of it");
                    assertEquals(maxAlpha, pa, "fill at a pixel the picture does not show fully opaque");
                    assertEquals(pa, texel >>> 24);
                } else if (own == p) {
                    assertEquals(pic.getRGB(x, y), texel, "own pixel changed");
                } else {
                    assertEquals(0, texel >>> 24, "part " + p + " shows " + x + "," + y + " outside its silhouette");
                }
            }
        }
        assertTrue(hiddenTotal > 0);
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2})
    void theTorsoContinuesUnderTheHangingArm(int variant) {
        HangingArmFigure f = HangingArmFigure.draw(variant);
        PartedCharacter pc = PartedCharacter.of(PartMapTest.figure(f));
        int covered = 0, filled = 0;
        for (int i = 0; i < f.torso.length; i++) {
            if (f.torso[i] && f.armR[i] && (f.picture.getRGB(i % f.width, i / f.width) >>> 24) == 255) {
                covered++;
                filled += pc.layers().isHidden(0, i % f.width, i / f.width) ? 1 : 0;
            }
        }
        assertTrue(covered > 500);
        assertTrue(filled >= 0.85 * covered, "torso under the arm filled: " + filled + " of " + covered);
    }

    private static Map<Integer, Integer> byGrid(CanvasMesh m) {
        Map<Integer, Integer> out = new HashMap<>();
        for (int v = 0; v < m.vertexCount(); v++) {
            out.put(m.gridIndex()[v], v);
        }
        return out;
    }
}
