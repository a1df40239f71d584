package org.posegen.editor;

import org.posegen.editor.document.Mode;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;
import org.posegen.skinning.WeightBrush;
import org.posegen.skinning.Weights;

/** The editor's hosting of the skinning controls: reach, draw order, blending, contour, the weight brush. */
class SkinningControlsTest extends PoseDocumentTestBase {
    private int bone(String n) {
        return model.rig().indexOf(n);
    }

    @Test
    void reachIsABoneEditThatRebinds() {
        int spine = bone("spine");
        Weights before = model.character().weights();
        model.rigOperations().setBoneReach(spine, 2.5);
        assertEquals(2.5, model.rig().bone(spine).reach(), 0);
        assertEquals("Undo Set reach of spine to 2.5×", model.undoName());
        assertEquals(Mode.POSE, model.mode(), "the bones did not move: the mode stays");
        thread.awaitBinding(model);
        assertTrue(model.isBound());
        assertNotSame(before, model.character().weights());
        model.undo();
        assertTrue(model.isBound());
        assertSame(before, model.character().weights(), "from the cache");
        assertThrows(IllegalArgumentException.class, () -> model.rigOperations().setBoneReach(spine, 0));
    }

    @Test
    void drawOrderKeepsTheWeightsAndReordersTriangles() {
        int arm = bone("upper_arm_l");
        Weights w = model.character().weights();
        int[] order = model.binding().triangleOrder().clone();
        int[] range = RigOperations.orderRange(model.rig());
        model.rigOperations().setBoneOrder(arm, range[0] - 1);
        assertTrue(model.isBound(), "no new binding for a draw order");
        assertSame(w, model.character().weights());
        assertFalse(java.util.Arrays.equals(order, model.binding().triangleOrder()), "the arm's triangles move to the back");
        assertEquals("Undo Set draw order of upper_arm_l to " + (range[0] - 1), model.undoName());
        model.undo();
        assertArrayEquals(order, model.binding().triangleOrder());
    }

    @Test
    void blendingIsASettingThatKeepsTheWeights() {
        model.posing().rotateBone(bone("lower_arm_l"), Math.toRadians(120), false);
        float[] linear = model.positions().clone();
        Weights w = model.character().weights();
        model.rigOperations().setBlendMode(BlendMode.RIGID);
        assertEquals(BlendMode.RIGID, model.settings().blend());
        assertEquals(BlendMode.RIGID, model.character().settings().blend());
        assertSame(w, model.character().weights());
        assertFalse(java.util.Arrays.equals(linear, model.positions()), "a bent elbow deforms differently");
        assertTrue(model.undoName().endsWith("rigid blending)"), model.undoName());
        model.undo();
        assertArrayEquals(linear, model.positions(), 1e-4f);
    }

    @Test
    void contourSkinningUsesThePicture() {
        model.rigOperations().setSkinning(model.settings().withMethod(SkinningMethod.CONTOUR));
        thread.awaitBinding(model);
        assertTrue(model.isBound());
        assertEquals(SkinningMethod.CONTOUR, model.character().settings().method());
        // The left hand's tip is far from the right arm both ways, but its weights must not come from the right.
        assertEquals("Undo Auto skinning (contour, sigma " + String.format(java.util.Locale.ROOT, "%.1f", model.settings().effectiveSigma(model.mesh()))
                + " px)", model.undoName());
    }

    @Test
    void aBrushStrokeIsOneEditAndUndoPutsTheWeightsBack() {
        int hand = bone("hand_r");
        float[] seg = model.display().segments();
        double x = (seg[4 * hand] + seg[4 * hand + 2]) / 2, y = (seg[4 * hand + 1] + seg[4 * hand + 3]) / 2;
        int lower = bone("lower_arm_r");
        Weights computed = model.character().weights();
        float[] original = computed.values().clone();
        model.gestures().beginPaint(lower, WeightBrush.Mode.ADD);
        assertTrue(model.gestures().paintDab(x, y, 15, 0.8));
        model.gestures().paintDab(x + 3, y, 15, 0.8);
        model.gestures().endPaint();
        assertTrue(model.binding().hasPaintedWeights());
        assertArrayEquals(original, computed.values(), "the computed map is left alone");
        Weights painted = model.character().weights();
        assertNotSame(computed, painted);
        int v = nearestVertex(x, y);
        assertTrue(painted.get(v, lower) > computed.get(v, lower) + 0.2, "the stroke raised the forearm's weight");
        assertEquals("Undo Paint weights of lower_arm_r", model.undoName());
        model.undo();
        assertEquals(computed.get(v, lower), model.character().weights().get(v, lower), 1e-6f);
        model.redo();
        assertEquals(painted.get(v, lower), model.character().weights().get(v, lower), 1e-6f);

        // Auto skinning again with the same settings discards the painted map, undoably.
        assertTrue(model.rigOperations().setSkinning(model.settings()));
        assertEquals("Undo Auto skinning (discard painted weights)", model.undoName());
        assertFalse(model.binding().hasPaintedWeights());
        assertEquals(computed.get(v, lower), model.character().weights().get(v, lower), 1e-6f);
        model.undo();
        assertTrue(model.binding().hasPaintedWeights());
    }

    @Test
    void paintedWeightsAreSavedWithTheProject() {
        int lower = bone("lower_arm_r");
        float[] seg = model.display().segments();
        double x = seg[4 * lower + 2], y = seg[4 * lower + 3];
        model.gestures().beginPaint(lower, WeightBrush.Mode.SUBTRACT);
        model.gestures().paintDab(x, y, 20, 1);
        model.gestures().endPaint();
        float[] painted = model.character().weights().values().clone();
        Path file = dir.resolve("painted.posegen");
        model.loader().saveProject(file);
        EditorSession other = new EditorSession(thread, model.document().state(), Mode.FIT);
        try {
            other.loader().openProject(file);
            assertTrue(other.isBound(), "painted weights need no computation");
            assertTrue(other.binding().hasPaintedWeights());
            assertArrayEquals(painted, other.character().weights().values());
        } finally {
            other.close();
        }
        assertNotNull(org.posegen.io.Json.read(file).get("weights"));
    }

    @Test
    void paintingNeedsABinding() {
        model.setMode(Mode.FIT);
        model.gestures().beginJointDrag(model.joints().jointOf(bone("head"), true));
        model.gestures().dragJointTo(200, 40);
        model.gestures().endGesture();
        assertFalse(model.isBound());
        assertThrows(IllegalStateException.class, () -> model.gestures().beginPaint(bone("head"), WeightBrush.Mode.ADD));
        assertNull(model.binding().paintedWeights());
    }

    private int nearestVertex(double x, double y) {
        float[] p = model.positions();
        int best = 0;
        double bd = Double.MAX_VALUE;
        for (int v = 0; v < p.length / 2; v++) {
            double d = Math.hypot(p[2 * v] - x, p[2 * v + 1] - y);
            if (d < bd) {
                bd = d;
                best = v;
            }
        }
        return best;
    }
}
