package org.posegen.skinning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Test;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.TestRigs;

class WeightBrushTest {
    private final SkeletonData rig = TestRigs.biped();
    private final CanvasMesh mesh = CanvasBuilder.build(400, 500, 5, null);
    private final WeightBrush brush = new WeightBrush(mesh, rig);
    private final float[] rest = mesh.restPositions();
    private final int spine = rig.indexOf("spine");
    private final int armL = rig.indexOf("upper_arm_l");

    @Test
    void everyModeKeepsEveryVertexNormalised() {
        Weights w = SkinningService.gaussian(mesh, rig, 20);
        for (WeightBrush.Mode mode : WeightBrush.Mode.values()) {
            for (int k = 0; k < 40; k++) {
                brush.dab(w, rest, (k * 7) % rig.boneCount(), mode, 100 + 5 * k, 100 + 8 * k, 30, 0.3 + 0.7 * (k % 3) / 2.0);
            }
        }
        ContourSkinningTest.assertNormalised(w);
    }

    @Test
    void addRaisesTheBoneUnderTheBrushAndLeavesTheRestAlone() {
        Weights w = SkinningService.gaussian(mesh, rig, 20);
        Weights before = w.copy();
        double cx = 150, cy = 200, radius = 25;
        WeightEdit edit = brush.dab(w, rest, spine, WeightBrush.Mode.ADD, cx, cy, radius, 0.6);
        assertTrue(edit.size() > 50, "vertices changed: " + edit.size());
        int raised = 0;
        for (int v = 0; v < mesh.vertexCount(); v++) {
            double d = Math.hypot(rest[2 * v] - cx, rest[2 * v + 1] - cy);
            if (d >= radius) {
                for (int b = 0; b < rig.boneCount(); b++) {
                    assertEquals(before.get(v, b), w.get(v, b), 0.0, "outside the brush, vertex " + v);
                }
            } else {
                assertTrue(w.get(v, spine) >= before.get(v, spine), "vertex " + v);
                if (w.get(v, spine) > before.get(v, spine)) {
                    raised++;
                }
            }
        }
        assertTrue(raised > 50);
        int centre = nearestVertex(cx, cy);
        assertEquals(before.get(centre, spine) + 0.6 * (1 - before.get(centre, spine)), w.get(centre, spine), 0.02);
        ContourSkinningTest.assertNormalised(w);
    }

    @Test
    void addScalesTheOtherBonesProportionally() {
        Weights w = SkinningService.gaussian(mesh, rig, 30);
        int v = nearestVertex(170, 150);
        Weights before = w.copy();
        brush.dab(w, rest, spine, WeightBrush.Mode.ADD, rest[2 * v], rest[2 * v + 1], 10, 0.5);
        double scale = (1 - w.get(v, spine)) / (1 - before.get(v, spine));
        for (int b = 0; b < rig.boneCount(); b++) {
            if (b != spine) {
                assertEquals(before.get(v, b) * scale, w.get(v, b), 1e-6, "bone " + b);
            }
        }
    }

    @Test
    void subtractingFromAVertexOnlyOnThatBoneHandsItToTheNeighboursBones() {
        Weights w = SkinningService.binary(mesh, rig);
        // a vertex on the spine whose right neighbour belongs to another bone
        int v = -1, other = -1;
        for (int i = 0; i + 1 < mesh.vertexCount() && v < 0; i++) {
            if (w.get(i, spine) == 1 && w.get(i + 1, spine) == 0 && rest[2 * i + 1] == rest[2 * i + 3]) {
                v = i;
                other = w.dominantBone(i + 1);
            }
        }
        assertTrue(v >= 0);
        brush.dab(w, rest, spine, WeightBrush.Mode.SUBTRACT, rest[2 * v], rest[2 * v + 1], 3, 1.0);
        assertEquals(0f, w.get(v, spine), 1e-6f);
        assertTrue(w.get(v, other) > 0.3, "the neighbour's bone takes over: " + w.get(v, other));
        ContourSkinningTest.assertNormalised(w);
    }

    @Test
    void subtractingInsideABonesOwnRegionHandsItToTheNextNearestBone() {
        Weights w = new Weights(mesh.vertexCount(), rig.boneCount());
        for (int v = 0; v < mesh.vertexCount(); v++) {
            w.values()[v * rig.boneCount() + spine] = 1;
        }
        int v = nearestVertex(200, 120); // on the spine's top end, where neck and shoulders start
        brush.dab(w, rest, spine, WeightBrush.Mode.SUBTRACT, 200, 120, 4, 0.5);
        assertEquals(0.5, w.get(v, spine), 0.05);
        int other = -1;
        for (int b = 0; b < rig.boneCount(); b++) {
            if (b != spine && w.get(v, b) > 0) {
                other = b;
            }
        }
        assertTrue(other >= 0);
        String name = rig.bone(other).name();
        assertTrue(name.equals("neck") || name.startsWith("shoulder"), "next nearest bone: " + name);
        ContourSkinningTest.assertNormalised(w);
    }

    @Test
    void smoothingLowersTheVarianceUnderTheBrush() {
        Weights w = SkinningService.binary(mesh, rig); // hard edges everywhere
        double cx = 110, cy = 150, radius = 30; // the elbow: upper arm meets lower arm
        double v0 = variance(w, armL, cx, cy, radius);
        for (int k = 0; k < 5; k++) {
            brush.dab(w, rest, armL, WeightBrush.Mode.SMOOTH, cx, cy, radius, 1.0);
        }
        double v1 = variance(w, armL, cx, cy, radius);
        assertTrue(v0 > 0.05, "a hard edge under the brush: " + v0);
        assertTrue(v1 < 0.7 * v0, "variance " + v0 + " -> " + v1);
        ContourSkinningTest.assertNormalised(w);
    }

    @Test
    void anEditUndoesAndRedoesAndADragFoldsIntoOne() {
        Weights w = SkinningService.gaussian(mesh, rig, 20);
        Weights start = w.copy();
        WeightEdit drag = WeightEdit.empty(rig.boneCount());
        for (int k = 0; k < 10; k++) {
            drag = drag.then(brush.dab(w, rest, armL, WeightBrush.Mode.ADD, 100 + 4 * k, 150, 15, 0.4));
        }
        Weights end = w.copy();
        assertTrue(drag.size() > 0);
        int[] vs = drag.vertices();
        int[] sorted = vs.clone();
        Arrays.sort(sorted);
        assertArrayEquals(sorted, vs);
        drag.undo(w);
        assertArrayEquals(start.values(), w.values());
        drag.redo(w);
        assertArrayEquals(end.values(), w.values());
    }

    @Test
    void badArgumentsAreRefused() {
        Weights w = SkinningService.binary(mesh, rig);
        assertThrows(IllegalArgumentException.class, () -> brush.dab(w, rest, 99, WeightBrush.Mode.ADD, 0, 0, 5, 1));
        assertThrows(IllegalArgumentException.class, () -> brush.dab(w, rest, 0, WeightBrush.Mode.ADD, 0, 0, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> brush.dab(w, rest, 0, WeightBrush.Mode.ADD, 0, 0, 5, 1.5));
        assertThrows(IllegalArgumentException.class, () -> brush.dab(w, new float[4], 0, WeightBrush.Mode.ADD, 0, 0, 5, 1));
        assertTrue(brush.dab(w, rest, 0, WeightBrush.Mode.ADD, 200, 200, 5, 0).isEmpty());
    }

    private int nearestVertex(double x, double y) {
        int best = 0;
        for (int v = 1; v < mesh.vertexCount(); v++) {
            if (Math.hypot(rest[2 * v] - x, rest[2 * v + 1] - y) < Math.hypot(rest[2 * best] - x, rest[2 * best + 1] - y)) {
                best = v;
            }
        }
        return best;
    }

    private double variance(Weights w, int bone, double cx, double cy, double radius) {
        double sum = 0, sum2 = 0;
        int n = 0;
        for (int v = 0; v < mesh.vertexCount(); v++) {
            if (Math.hypot(rest[2 * v] - cx, rest[2 * v + 1] - cy) < radius * 0.7) {
                double x = w.get(v, bone);
                sum += x;
                sum2 += x * x;
                n++;
            }
        }
        double mean = sum / n;
        return sum2 / n - mean * mean;
    }
}
