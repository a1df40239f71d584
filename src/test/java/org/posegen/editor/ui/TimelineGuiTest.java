package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.awt.event.KeyEvent;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;

import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.animation.ResolvedClip;
import org.posegen.animation.Timeline;
import org.posegen.editor.AnimationExport;
import org.posegen.editor.ExportOptions;
import org.posegen.frames.FrameView;
import org.posegen.skeleton.Skeleton;

/**
 * The timeline in a real editor window on the default character: two keys added with K, the
 * playhead dragged (the character follows), Space plays the clip, the clip exported as a GIF (read
 * back: its frame count), undo takes the last key away. Keys and mouse through java.awt.Robot.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class TimelineGuiTest extends ScriptedWindowGuiTest {
    @TempDir
    static Path dir;

    private Timeline timeline() {
        return GuiDriver.get(() -> gui.model().document().timeline());
    }

    private double playhead() {
        return GuiDriver.get(() -> gui.window.commands().timeline().playback().time());
    }

    /** The screen point of time {@code t} on the ruler, at its diamonds' height. */
    private Point ruler(double t) {
        return GuiDriver.get(() -> {
            TimelineRuler r = gui.window.timeline().ruler();
            Point o = r.getLocationOnScreen();
            return new Point(o.x + r.x(t), o.y + r.getHeight() / 2 + 4);
        });
    }

    /** The turn from angle a to angle b, degrees in (-180, 180]. */
    private static double turn(double a, double b) {
        double d = ((b - a) % 360 + 360) % 360;
        return d > 180 ? d - 360 : d;
    }

    private double shownAngle(String bone) {
        return GuiDriver.get(() -> Math.toDegrees(gui.model().display().angle(gui.model().rig().indexOf(bone))));
    }

    @Test
    @Order(1)
    void twoKeysAddedWithK() {
        gui.awaitBound();
        gui.focusView();
        gui.key(KeyEvent.VK_K);
        assertEquals(1, timeline().keyCount(), "K adds a key at the playhead");
        gui.click(ruler(1));
        gui.waitFor("the playhead is at 1 s", () -> Math.abs(playhead() - 1) < 1e-9, 5_000);
        int arm = GuiDriver.get(() -> gui.model().rig().indexOf("upper_arm_r"));
        GuiDriver.on(() -> gui.model().selectBone(arm));
        gui.focusView();
        for (int i = 0; i < 6; i++) {
            gui.key(KeyEvent.VK_LEFT, KeyEvent.VK_SHIFT); // 10 degrees each
        }
        gui.key(KeyEvent.VK_K);
        Timeline t = timeline();
        assertEquals(2, t.keyCount());
        assertEquals(1, t.key(1).time(), 0);
        double rest = t.key(0).pose().anglesDegrees().get("upper_arm_r");
        assertEquals(60, turn(rest, t.key(1).pose().anglesDegrees().get("upper_arm_r")), 1e-3, "the key holds the arm as turned");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        gui.screenshot("timeline-1-two-keys");
    }

    @Test
    @Order(2)
    void draggingThePlayheadPosesTheCharacterLive() {
        Timeline t = timeline();
        double a0 = t.key(0).pose().anglesDegrees().get("upper_arm_r");
        double docPose = GuiDriver.get(() -> gui.model().pose().rotation(gui.model().rig().indexOf("upper_arm_r")));
        Point from = ruler(0.05), to = ruler(0.5);
        gui.robot.mouseMove(from.x, from.y);
        gui.idle();
        gui.robot.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        gui.idle();
        for (int i = 1; i <= 10; i++) {
            gui.robot.mouseMove(from.x + (to.x - from.x) * i / 10, from.y);
            GuiDriver.sleep(15);
        }
        gui.idle();
        double mid = shownAngle("upper_arm_r");
        gui.screenshot("timeline-2-scrubbing");
        gui.robot.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        gui.idle();
        assertEquals(0.5, playhead(), 1 / 24.0 + 1e-9, "the playhead follows the pointer on the frame grid");
        double expected = GuiDriver.get(() -> {
            ResolvedClip r = ResolvedClip.of(gui.model().document().timeline().toClip(), gui.model().rig());
            Skeleton s = new Skeleton(gui.model().rig());
            r.pose(playhead(), s, new double[gui.model().rig().boneCount()]);
            return Math.toDegrees(s.angle(gui.model().rig().indexOf("upper_arm_r")));
        });
        assertEquals(expected, mid, 1e-3, "the character shows the clip at the playhead, as animate renders it");
        assertTrue(turn(a0, mid) > 10 && turn(a0, mid) < 50, "between the keys: " + mid + " from " + a0);
        assertEquals(docPose, GuiDriver.get(() -> gui.model().pose().rotation(gui.model().rig().indexOf("upper_arm_r"))), 0,
                "scrubbing changes no pose in the document");
        assertEquals(2, timeline().keyCount());

        // onion skin on: the keys before and after the playhead drawn faint behind the character
        gui.focusView();
        gui.key(KeyEvent.VK_O);
        assertTrue(GuiDriver.get(() -> gui.window.view().onion().shown()));
        gui.screenshot("timeline-3-onion-skin");
    }

    @Test
    @Order(3)
    void spacePlaysTheClipToItsEnd() {
        gui.click(ruler(0));
        gui.focusView();
        gui.key(KeyEvent.VK_SPACE);
        assertTrue(gui.poll(() -> gui.window.commands().timeline().playback().isPlaying() || playhead() > 0.99, 2_000),
                "Space starts playing");
        gui.waitFor("the playhead moves on", () -> playhead() > 0.2, 5_000);
        gui.screenshot("timeline-4-playing");
        gui.waitFor("a clip that does not loop stops at its end",
                () -> !gui.window.commands().timeline().playback().isPlaying(), 10_000);
        assertEquals(1, playhead(), 0);
        assertEquals(0, turn(timeline().key(1).pose().anglesDegrees().get("upper_arm_r"), shownAngle("upper_arm_r")), 1e-3);
    }

    @Test
    @Order(4)
    void theClipExportsAsAGifOfItsFrames() throws Exception {
        Path gif = dir.resolve("raise.gif");
        gui.prompts.answer(new Prompts.AnimationRequest(gif, "raise", 24, ExportCommands.CURRENT_POSE, ExportCommands.REST_POSE,
                new ExportOptions(0.5, false, false), true, AnimationExport.Format.GIF, FrameView.Bounds.FIT));
        gui.perform("file.exportAnimation"); // returns when the modal progress dialog closes
        gui.waitFor("the GIF is written", () -> Files.exists(gif), 60_000);
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        int expected = timeline().toClip().frameCount();
        assertEquals(25, expected, "1 s at 24 fps, once: both ends");
        Iterator<ImageReader> it = ImageIO.getImageReadersByFormatName("gif");
        ImageReader reader = it.next();
        try (ImageInputStream in = ImageIO.createImageInputStream(new File(gif.toString()))) {
            reader.setInput(in);
            assertEquals(expected, reader.getNumImages(true), "one GIF frame per clip frame");
        } finally {
            reader.dispose();
        }
    }

    @Test
    @Order(5)
    void undoTakesTheLastKeyAway() {
        assertEquals("Undo Add key at 1 s", GuiDriver.get(() -> gui.model().undoName()));
        gui.perform("edit.undo"); // (after the modal export dialog the window need not have the keyboard focus)
        assertEquals(1, timeline().keyCount(), "undo removes a key");
        gui.perform("edit.redo");
        assertEquals(2, timeline().keyCount(), "redo puts it back");
        assertFalse(gui.prompts.failures.size() > 0, gui.prompts.failures.toString());
    }

    @Test
    @Order(6)
    void theExportDialogsPreselectFitWhenTheCharacterLeavesThePicture() {
        gui.prompts.offeredBounds.clear();
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportPng");
        assertEquals(FrameView.Bounds.PICTURE, gui.prompts.offeredBounds.get(0), "standing, the character fits its picture");
        GuiDriver.on(() -> gui.model().posing().rotateBone(gui.model().rig().indexOf("spine"), Math.toRadians(90), false));
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportPng");
        assertEquals(FrameView.Bounds.FIT, gui.prompts.offeredBounds.get(1), "lying down it does not: fit");
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportAnimation");
        assertEquals(FrameView.Bounds.PICTURE, gui.prompts.offeredBounds.get(2), "the clip's frames stay inside");
        GuiDriver.on(() -> gui.window.commands().timeline().addKey()); // the key at the playhead (1 s) now lying down
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportAnimation");
        assertEquals(FrameView.Bounds.FIT, gui.prompts.offeredBounds.get(3), "a frame of the clip leaves the picture: fit");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    @Test
    @Order(7)
    void aKeyIsDraggedToAnotherTimeAndItsMenuSetsTheEase() {
        GuiDriver.on(() -> gui.window.commands().timeline().playback().seek(0));
        gui.drag(ruler(1), ruler(1.5), 12);
        Timeline t = timeline();
        assertEquals(2, t.keyCount());
        assertEquals(1.5, t.key(1).time(), 1e-9, "the key follows the pointer on the frame grid");
        assertEquals("Undo Move key from 1 s to 1.5 s", GuiDriver.get(() -> gui.model().undoName()), "one edit");

        Point key0 = ruler(0);
        gui.robot.mouseMove(key0.x, key0.y);
        gui.idle();
        gui.robot.mousePress(java.awt.event.InputEvent.BUTTON3_DOWN_MASK);
        gui.robot.mouseRelease(java.awt.event.InputEvent.BUTTON3_DOWN_MASK);
        gui.waitFor("the key's menu is open", () -> smoothItem() != null && smoothItem().isShowing(), 5_000);
        gui.screenshot("timeline-5-ease-menu");
        gui.click(smoothItem());
        gui.waitFor("the ease is set", () -> timeline().key(0).ease() == org.posegen.animation.Ease.SMOOTH, 5_000);
        assertEquals("Undo Set ease of key at 0 s to smooth", GuiDriver.get(() -> gui.model().undoName()));
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    /** The "smooth" item of the open key menu, or null. */
    private java.awt.Component smoothItem() {
        return GuiDriver.get(() -> {
            for (java.awt.Window w : java.awt.Window.getWindows()) {
                java.awt.Component c = EditorWindow.findByName(w, "timeline.ease.smooth");
                if (c != null && c.isShowing()) {
                    return c;
                }
            }
            return null;
        });
    }

    @Test
    @Order(8)
    void theClipIsSavedToAFileAndOpenedAgain() throws Exception {
        Path file = dir.resolve("lying.json");
        Timeline before = timeline();
        gui.prompts.answer(file);
        gui.perform("file.saveClip");
        assertTrue(Files.exists(file));
        gui.perform("file.newClip");
        assertEquals(0, timeline().keyCount());
        gui.prompts.answer(file);
        gui.perform("file.openClip");
        Timeline t = timeline();
        assertEquals(before.keyCount(), t.keyCount());
        assertEquals(before.key(1).time(), t.key(1).time(), 0);
        assertEquals(before.key(0).ease(), t.key(0).ease());
        assertEquals("Undo Open clip lying.json", GuiDriver.get(() -> gui.model().undoName()));
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    @Test
    @Order(9)
    void ctrlWheelZoomsTheRulerAroundTheMouseAndTheWheelScrollsIt() {
        int w0 = ruler(1).x - ruler(0).x;
        Point at = ruler(1);
        gui.robot.mouseMove(at.x, at.y);
        gui.idle();
        gui.robot.keyPress(KeyEvent.VK_CONTROL);
        gui.robot.mouseWheel(-3); // away from the user: closer
        gui.robot.keyRelease(KeyEvent.VK_CONTROL);
        gui.idle();
        int w1 = ruler(1).x - ruler(0).x;
        assertTrue(w1 > 1.5 * w0, "a second is wider after zooming in: " + w0 + " -> " + w1 + " px");
        assertEquals(at.x, ruler(1).x, 3, "the time under the mouse stayed under it");
        gui.screenshot("timeline-zoomed");
        gui.robot.mouseWheel(2); // scroll later
        gui.idle();
        assertTrue(ruler(1).x < at.x - 5, "scrolling moved the view to later times");
        assertEquals(w1, ruler(1).x - ruler(0).x, 1, "scrolling keeps the zoom");
        gui.robot.keyPress(KeyEvent.VK_CONTROL);
        gui.robot.mouseWheel(40);
        gui.robot.keyRelease(KeyEvent.VK_CONTROL);
        gui.idle();
        assertEquals(w0, ruler(1).x - ruler(0).x, 1, "zooming out stops at the whole clip");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    @Test
    @Order(10)
    void aClipSlowerThanOneFrameASecondKeepsItsRate() {
        GuiDriver.on(() -> gui.window.commands().timeline().clips().setFps(0.5));
        gui.idle();
        GuiDriver.on(() -> gui.window.timeline().refresh());
        gui.idle();
        javax.swing.JSpinner spinner = (javax.swing.JSpinner) GuiDriver.get(
                () -> EditorWindow.findByName(gui.window.timeline(), "timeline.fps"));
        assertEquals(0.5, GuiDriver.get(() -> ((Number) spinner.getValue()).doubleValue()), 1e-9, "the spinner shows 0.5 fps");
        assertEquals(0.5, timeline().fps(), 1e-9, "showing it did not change the clip's rate");
        GuiDriver.on(() -> gui.window.commands().timeline().clips().setFps(24));
        gui.idle();
    }
}
