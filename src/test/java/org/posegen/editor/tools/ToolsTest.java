package org.posegen.editor.tools;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Queue;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.skeleton.LocalPose;
import org.posegen.editor.document.WeightKey;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.io.PictureIO;
import org.posegen.picking.Camera;
import org.posegen.picking.Picker;
import org.posegen.picking.Ray;
import org.posegen.skinning.BindSettings;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.TestRigs;

/** The pointer tools without a window: a camera, a picker and the model, pointer positions in screen pixels. */
class ToolsTest {
    private final Queue<Runnable> queue = new java.util.concurrent.ConcurrentLinkedQueue<>();
    private EditorSession model;
    private final Camera camera = new Camera();
    private final Picker picker = new Picker(5, 14);
    private final Ray ray = new Ray();
    private final Picker.Hit hit = new Picker.Hit();
    private ToolContext context;

    @BeforeEach
    void open() {
        SkeletonData rig = TestRigs.biped();
        BufferedImage pic = PictureIO.toArgb(TestRigs.pictureOf(rig, 400, 500));
        BindSettings s = new BindSettings(SkinningMethod.GAUSSIAN, Double.NaN, 10, true);
        model = new EditorSession(queue::add, new DocumentState(pic, null, s.canvasFor(pic), rig, s,
                LocalPose.rest(rig)), Mode.POSE);
        model.bindNow();
        camera.setViewport(800, 1000);
        camera.set(0, 0, 2); // 2 screen px per picture px
        context = new ToolContext() {
            public EditorSession model() {
                return model;
            }

            public Camera camera() {
                return camera;
            }

            public Picker.Hit pick(double sx, double sy) {
                camera.ray(sx, sy, ray);
                return picker.pick(ray, camera.unitsPerPixel(), model.controlPoints(), model.display().segments(), model.selectedBone(), hit);
            }

            public Ray ray(double sx, double sy) {
                return camera.ray(sx, sy, ray);
            }

            public double rotationStep() {
                return Math.toRadians(3);
            }

            public void repaint() {
            }
        };
    }

    @AfterEach
    void close() {
        model.close();
    }

    private Pointer at(double pictureX, double pictureY) {
        return Pointer.at(camera.toScreenX(pictureX), camera.toScreenY(pictureY));
    }

    @Test
    void aClickWithARotateToolTurnsByTheStep() {
        int arm = model.rig().indexOf("upper_arm_r");
        double a = model.display().angle(arm);
        RotateTool ccw = new RotateTool(true);
        ccw.pressed(context, at(265, 147.5));
        ccw.released(context, at(265, 147.5));
        assertEquals(3, Math.toDegrees(model.display().angle(arm) - a), 1e-3);
        assertEquals(arm, model.selectedBone());
        RotateTool cw = new RotateTool(false);
        cw.pressed(context, at(265, 147.5));
        cw.released(context, at(265, 147.5));
        assertEquals(0, Math.toDegrees(model.display().angle(arm) - a), 1e-3);
        assertEquals("Undo Rotate upper_arm_r by -3°", model.undoName());
    }

    @Test
    void aDragWithARotateToolFollowsThePointer() {
        int arm = model.rig().indexOf("lower_arm_r"); // from (290,150) to (340,155)
        RotateTool t = new RotateTool(true);
        t.pressed(context, at(320, 153));
        for (int i = 1; i <= 10; i++) {
            double ang = Math.toRadians(9 * i);
            t.dragged(context, at(290 + 40 * Math.cos(ang), 150 - 40 * Math.sin(ang)));
        }
        t.released(context, at(290, 110));
        assertEquals(90, Math.toDegrees(model.display().angle(arm)), 0.5, "points up, at the pointer");
        assertEquals("Undo Rotate lower_arm_r by 95.7°", model.undoName(), "from -5.7° at rest to 90°");
    }

    @Test
    void pressingThePictureAwayFromBonesTakesItsMainBone() {
        RotateTool t = new RotateTool(true);
        // On the thick head stroke, beside the head bone's kite.
        t.pressed(context, at(215, 80));
        assertEquals(model.rig().indexOf("head"), model.selectedBone());
        t.released(context, at(215, 80));
    }

    @Test
    void theMoveToolDragsJointsAndBones() {
        MoveTool m = new MoveTool();
        m.pressed(context, at(110, 150)); // the left elbow's control point
        assertEquals(Mode.FIT, model.mode());
        m.dragged(context, at(115, 160));
        m.dragged(context, at(120, 170));
        m.released(context, at(120, 170));
        assertEquals(120, model.rig().bone(model.rig().indexOf("upper_arm_l")).endX(), 0.1);
        assertEquals(170, model.rig().bone(model.rig().indexOf("lower_arm_l")).startY(), 0.1);

        m.pressed(context, at(200, 95)); // the head bone's middle
        m.dragged(context, at(210, 95));
        m.released(context, at(210, 95));
        assertEquals(210, model.rig().bone(model.rig().indexOf("head")).endX(), 0.1, "moved with the pointer");
        assertEquals(210, model.rig().bone(model.rig().indexOf("head")).startX(), 0.1);
    }

    @Test
    void tinyMovesAreClicksNotDrags() {
        MoveTool m = new MoveTool();
        m.pressed(context, at(110, 150));
        m.dragged(context, at(110.5, 150.5)); // one screen pixel
        m.released(context, at(110.5, 150.5));
        assertFalse(model.canUndo(), "no edit for a click");
        assertEquals(model.rig().indexOf("lower_arm_l"), model.selectedBone(), "the joint's bone is selected");
    }

    @Test
    void theCameraToolPansAndSelects() {
        CameraTool c = new CameraTool();
        double x0 = camera.viewX();
        c.pressed(context, Pointer.at(100, 100));
        c.dragged(context, Pointer.at(140, 100));
        c.released(context, Pointer.at(140, 100));
        assertEquals(x0 - 20, camera.viewX(), 1e-9, "40 screen px at 2x is 20 picture px");
        c.pressed(context, at(200, 200));
        c.released(context, at(200, 200));
        assertEquals(model.rig().indexOf("spine"), model.selectedBone());
    }

    @Test
    void theBrushPaintsTheSelectedBoneInOneStroke() {
        WeightBrushTool b = new WeightBrushTool();
        int spine = model.rig().indexOf("spine");
        b.pressed(context, at(200, 200)); // no bone selected: this press selects the spine
        b.released(context, at(200, 200));
        assertEquals(spine, model.selectedBone());
        assertFalse(model.canUndo());
        b.pressed(context, at(170, 150));
        b.dragged(context, at(170, 170));
        b.dragged(context, at(170, 190));
        b.released(context, at(170, 190));
        assertTrue(model.binding().hasPaintedWeights());
        assertEquals("Undo Paint weights of spine", model.undoName());
        model.undo();
        assertFalse(model.canUndo(), "one stroke, one edit");
    }

    @Test
    void hintsTellThatTheBindingFollowsByItself() {
        MoveTool move = new MoveTool();
        assertTrue(move.hint(context).contains("bound again when you let go"), move.hint(context));
        assertTrue(move.hint(context).startsWith("Fitting:"), "no fit, no joints to check: " + move.hint(context));
        var head = model.rig().bone(model.rig().indexOf("head"));
        var knee = model.rig().bone(model.rig().indexOf("upper_leg_l"));
        model.loader().showFit(new org.posegen.editor.AutoFit.Outcome(model.rig(), org.posegen.editor.FitCheck.of(java.util.List.of(
                new org.posegen.skeleton.fit.UnsureJoint("head", false, head.endX(), head.endY()),
                new org.posegen.skeleton.fit.UnsureJoint("upper_leg_l", false, knee.endX(), knee.endY()))), "fitted", true));
        assertTrue(move.hint(context).startsWith("2 joints to check (red). Fitting:"), move.hint(context));
        WeightBrushTool b = new WeightBrushTool();
        assertTrue(b.hint(context).startsWith("Paint weights of the bone you press on"), b.hint(context));
        model.setMode(org.posegen.editor.document.Mode.FIT);
        model.gestures().beginJointDrag(model.joints().jointOf(model.rig().indexOf("head"), true));
        model.gestures().dragJointTo(210, 40);
        model.gestures().endGesture(); // now binding in the background
        assertFalse(model.isBound());
        String h = b.hint(context);
        assertTrue(h.contains("binding the picture") && !h.contains("Auto skinning"), h);
    }

    @Test
    void theIkToolPutsTheForearmsEndAtThePointerTurningTwoBonesInOneEdit() {
        int upper = model.rig().indexOf("upper_arm_r"), lower = model.rig().indexOf("lower_arm_r");
        int hand = model.rig().indexOf("hand_r");
        float[] s = model.display().segments();
        double handAngle = model.display().angle(hand) - model.display().angle(lower);
        IkTool t = new IkTool();
        // press on the forearm near its end (340, 155), drag so that the end goes to (300, 90)
        t.pressed(context, at(335, 154.5));
        t.dragged(context, at(320, 120));
        t.dragged(context, at(295, 89.5));
        t.released(context, at(295, 89.5));
        s = model.display().segments();
        assertEquals(300, s[4 * lower + 2], 0.5, "the forearm's end follows the pointer, keeping the grab offset");
        assertEquals(90, s[4 * lower + 3], 0.5);
        assertEquals(240, s[4 * upper], 1e-3, "the shoulder stays");
        assertEquals(handAngle, model.display().angle(hand) - model.display().angle(lower), 1e-5, "the hand rides along (float segments)");
        assertEquals("Undo Reach with lower_arm_r (IK, 2 bones)", model.undoName());
        model.undo();
        assertFalse(model.canUndo(), "the whole drag was one edit");

        // Shift turns three bones: the shoulder too
        t.pressed(context, new Pointer(camera.toScreenX(335), camera.toScreenY(154.5), true, false, false));
        t.dragged(context, at(300, 60));
        t.released(context, at(300, 60));
        assertEquals("Undo Reach with lower_arm_r (IK, 3 bones)", model.undoName());
        assertTrue(Math.abs(model.pose().rotation(model.rig().indexOf("shoulder_r"))) > 1e-6, "the shoulder turned");
    }

    /** Runs what the background hands to the model's thread until the part map is made (at most 20 s). */
    private void awaitMap() {
        long end = System.nanoTime() + 20_000_000_000L;
        while (model.parts().map() == null) {
            assertTrue(System.nanoTime() < end, "the part map was not made within 20 s");
            Runnable r = queue.poll();
            if (r != null) {
                r.run();
            } else {
                Thread.onSpinWait();
            }
        }
    }

    @Test
    void thePartBrushGrowsThePartPressedInWithOneEditPerStroke() {
        PartBrushTool brush = new PartBrushTool();
        brush.pressed(context, at(200, 60));
        assertFalse(model.canUndo(), "parts off: the brush does nothing");
        model.parts().setOn(true);
        model.setMode(brush.mode());
        assertEquals("Part brush: cutting body parts…", brush.hint(context), "the map is made in the background");
        brush.pressed(context, at(200, 60));
        assertFalse(model.parts().brushing(), "meanwhile the brush does nothing");
        assertEquals("Part here: – (cutting…)", brush.pointerNote(context, 200, 160));
        assertEquals(CursorKind.WAIT, brush.hoverCursor(context, at(200, 160)), "the wait cursor meanwhile");
        awaitMap();
        assertEquals(CursorKind.HAND, brush.hoverCursor(context, at(200, 160)), "the hand over a part");
        assertEquals(CursorKind.DEFAULT, brush.hoverCursor(context, at(5, 5)), "the arrow over the background");
        assertEquals("Part here: torso", brush.pointerNote(context, 200, 160), "the status bar names the part under the mouse");
        assertEquals("Part here: – (no picture)", brush.pointerNote(context, 5, 5));
        int head = model.parts().partAt(200, 60), torso = model.parts().partAt(200, 160);
        assertTrue(head != torso && head >= 0 && torso >= 0);
        brush.pressed(context, at(200, 60));
        for (double y = 70; y <= 160; y += 3) {
            brush.dragged(context, at(200, y));
        }
        brush.released(context, at(200, 160));
        assertEquals(head, model.parts().partAt(200, 160), "the head reaches where the stroke ended");
        assertEquals(torso, model.parts().partAt(215, 160), "beyond the brush the torso stays");
        assertTrue(model.undoName().startsWith("Undo Move pixels to "), model.undoName());
        model.undo();
        assertEquals(torso, model.parts().partAt(200, 160), "one undo takes the stroke back");
        assertEquals("Undo Body parts on", model.undoName());
    }

    @Test
    void aPartToolsRadiusStaysWithinItsBounds() {
        PartCutTool cut = new PartCutTool();
        cut.setRadiusPx(1000);
        assertEquals(PartTool.MAX_RADIUS_PX, cut.brushRadiusPx());
        cut.setRadiusPx(0.5);
        assertEquals(PartTool.MIN_RADIUS_PX, cut.brushRadiusPx());
        assertThrows(IllegalArgumentException.class, () -> cut.setRadiusPx(Double.NaN));
    }

    @Test
    void theCutToolSeparatesAlongTheStrokeWithOneEdit() {
        model.parts().setOn(true);
        awaitMap();
        PartCutTool cut = new PartCutTool();
        model.setMode(cut.mode());
        int head = model.parts().map().groups().partOf(model.rig().indexOf("head"));
        double x = model.parts().map().groups().joint(head)[0];
        int y = (int) model.parts().map().groups().joint(head)[1] - 40;
        while (model.parts().partAt(x, y) != head) {
            y++;
        }
        while (model.parts().partAt(x, y) == head) {
            y++;
        }
        double line = y + 6; // 6 px below the automatic cut, drawn with a 12 px radius (24 screen px at zoom 2)
        cut.pressed(context, at(x - 15, line));
        for (double sx = x - 12; sx <= x + 15; sx += 3) {
            cut.dragged(context, at(sx, line));
        }
        float[] drawn = cut.stroke();
        cut.released(context, at(x + 15, line));
        assertEquals(0, cut.stroke().length, "the stroke is done");
        assertTrue(drawn.length >= 8 && Math.abs(drawn[1] - line) < 1e-3, java.util.Arrays.toString(drawn) + " at " + line + ", " + model.undoName());
        assertEquals(head, model.parts().partAt(x, y + 3), "the head reaches the stroke");
        assertTrue(model.undoName().startsWith("Undo Cut "), model.undoName());
        model.undo();
        assertEquals(null, model.document().partLabels(model.document().partKey()));
        assertTrue(model.parts().partAt(x, y + 3) != head);
    }
}
