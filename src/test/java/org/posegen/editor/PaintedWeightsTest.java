package org.posegen.editor;

import org.posegen.editor.document.Mode;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.function.Consumer;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.skinning.SkinningMethod;
import org.posegen.skinning.WeightBrush;

/**
 * Painted weights against changes that bind afresh (reach, method, sigma, the rig, a new picture):
 * the user is told, and undo puts the very painted map back in use. Also the weight under a point.
 */
class PaintedWeightsTest {
    static final String REPLACED_GAUSSIAN = "Painted weights replaced by a new gaussian bind; Undo restores them";

    @TempDir
    Path dir;
    private final ModelThread thread = new ModelThread();
    private EditorSession model;
    private float[] painted;

    @BeforeEach
    void paint() throws Exception {
        model = TestDocuments.model(thread, dir, Mode.POSE);
        int lower = model.rig().indexOf("lower_arm_r");
        float[] seg = model.display().segments();
        model.gestures().beginPaint(lower, WeightBrush.Mode.ADD);
        assertTrue(model.gestures().paintDab(seg[4 * lower + 2], seg[4 * lower + 3], 25, 0.9));
        model.gestures().endPaint();
        assertTrue(model.binding().hasPaintedWeights());
        assertNull(model.takeNotice(), "painting itself needs no notice");
        painted = model.character().weights().values().clone();
    }

    @AfterEach
    void close() {
        model.close();
    }

    /** Makes the change, checks the notice and that the painted map is out of use, then undoes it. */
    private void discardsThenUndoRestores(String expectedNotice, Consumer<EditorSession> change) {
        change.accept(model);
        assertEquals(expectedNotice, model.takeNotice());
        assertNull(model.takeNotice(), "a notice is told once");
        thread.awaitBinding(model);
        assertTrue(model.isBound());
        assertFalse(model.binding().hasPaintedWeights(), "the new binding is computed, not painted");
        assertFalse(java.util.Arrays.equals(painted, model.character().weights().values()));

        model.undo();
        assertEquals("Painted weights restored", model.takeNotice());
        thread.awaitBinding(model);
        assertTrue(model.isBound(), "no computation needed: the painted map is at hand");
        assertTrue(model.binding().hasPaintedWeights());
        assertArrayEquals(painted, model.character().weights().values(), "the painted map is back, unchanged");
        assertArrayEquals(painted, model.binding().paintedWeights().values(), "and is what a save writes");

        model.redo();
        assertEquals(expectedNotice, model.takeNotice(), "redo discards them again, and says so");
        thread.awaitBinding(model);
        assertFalse(model.binding().hasPaintedWeights());
        model.undo();
        thread.awaitBinding(model);
        assertArrayEquals(painted, model.character().weights().values());
    }

    @Test
    void reach() {
        discardsThenUndoRestores(REPLACED_GAUSSIAN, m -> m.rigOperations().setBoneReach(m.rig().indexOf("spine"), 2));
    }

    @Test
    void skinningMethod() {
        discardsThenUndoRestores("Painted weights replaced by a new binary bind; Undo restores them",
                m -> m.rigOperations().setSkinning(m.settings().withMethod(SkinningMethod.BINARY)));
    }

    @Test
    void sigma() {
        discardsThenUndoRestores(REPLACED_GAUSSIAN, m -> m.rigOperations().setSkinning(m.settings().withSigma(m.settings().effectiveSigma(m.mesh()) * 1.5)));
    }

    @Test
    void aFittingDrag() {
        discardsThenUndoRestores(REPLACED_GAUSSIAN, m -> {
            m.gestures().beginJointDrag(m.joints().jointOf(m.rig().indexOf("head"), false));
            m.gestures().dragJointTo(m.joints().x(m.joints().jointOf(m.rig().indexOf("head"), false)) + 15,
                    m.joints().y(m.joints().jointOf(m.rig().indexOf("head"), false)));
            m.gestures().endGesture();
        });
    }

    @Test
    void anotherRig() {
        discardsThenUndoRestores(REPLACED_GAUSSIAN, m -> m.rigOperations().replaceRig(org.posegen.testutil.TestRigs.biped().withBones(
                shifted(m.rig(), 10)), "Load rig shifted"));
    }

    @Test
    void autoSkinningAgainWithTheSameSettings() {
        discardsThenUndoRestores(REPLACED_GAUSSIAN, m -> m.rigOperations().setSkinning(m.settings()));
    }

    @Test
    void importingAPictureAndUndoingIt() throws Exception {
        BufferedImage other = TestDocuments.picture();
        Path f = dir.resolve("other.png");
        ImageIO.write(other, "png", f.toFile());
        discardsThenUndoRestores(REPLACED_GAUSSIAN, m -> m.loader().importPicture(f));
    }

    @Test
    void changesThatKeepTheWeightsSayNothing() {
        model.rigOperations().setBlendMode(org.posegen.skinning.BlendMode.RIGID);
        model.rigOperations().setBoneOrder(model.rig().indexOf("head"), 99);
        model.rigOperations().renameBone(model.rig().indexOf("head"), "skull");
        model.posing().rotateBone(0, 0.3, false);
        assertNull(model.takeNotice());
        assertTrue(model.binding().hasPaintedWeights());
        assertArrayEquals(painted, model.character().weights().values());
    }

    @Test
    void weightUnderAPointInterpolatesTheTriangleThere() {
        int lower = model.rig().indexOf("lower_arm_r");
        org.posegen.skinning.Weights w = model.character().weights();
        float[] p = model.positions();
        int[] t = model.mesh().triangles();
        int a = t[0], b = t[1], c = t[2];
        double x = (p[2 * a] + p[2 * b] + p[2 * c]) / 3, y = (p[2 * a + 1] + p[2 * b + 1] + p[2 * c + 1]) / 3;
        assertEquals((w.get(a, lower) + w.get(b, lower) + w.get(c, lower)) / 3, model.binding().weightAt(x, y, lower), 1e-5);
        assertEquals(w.get(a, lower), model.binding().weightAt(p[2 * a], p[2 * a + 1], lower), 1e-5, "at a vertex: its weight");
        assertTrue(Double.isNaN(model.binding().weightAt(-50, -50, lower)), "no picture there");
        model.posing().rotateBone(model.rig().indexOf("upper_arm_r"), 0.3, false);
        float[] q = model.positions();
        assertEquals(w.get(a, lower), model.binding().weightAt(q[2 * a], q[2 * a + 1], lower), 1e-5, "on the picture as shown");
    }

    private static java.util.List<org.posegen.skeleton.BoneData> shifted(org.posegen.skeleton.SkeletonData rig, double dx) {
        java.util.List<org.posegen.skeleton.BoneData> r = new java.util.ArrayList<>();
        for (org.posegen.skeleton.BoneData d : rig.bones()) {
            r.add(new org.posegen.skeleton.BoneData(d.name(), d.parent(), d.startX() + dx, d.startY(), d.endX() + dx, d.endY(),
                    d.reach(), d.order()));
        }
        return r;
    }
}
