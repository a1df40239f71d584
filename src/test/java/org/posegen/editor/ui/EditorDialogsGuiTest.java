package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Point;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.SwingUtilities;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.editor.ExportOptions;
import org.posegen.editor.document.Mode;
import org.posegen.io.InputException;

/**
 * The editor's views and real dialogs: heat map, wireframe, the weight brush, the animation export
 * dialog, the PNG export file chooser, an error report, the unsaved-changes question, and the
 * export progress dialog with its cancel button. Screenshots of each (see {@link GuiDriver}).
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class EditorDialogsGuiTest extends ScriptedWindowGuiTest {
    @TempDir
    static Path dir;
    private SwingPrompts real;

    @BeforeAll
    void start() {
        real = gui == null ? null : GuiDriver.get(() -> new SwingPrompts(gui.window, dir));
    }

    private int bone(String n) {
        return GuiDriver.get(() -> gui.model().rig().indexOf(n));
    }

    @Test
    @Order(1)
    void heatMapShowsTheSelectedBonesWeights() {
        int arm = bone("upper_arm_l");
        GuiDriver.on(() -> gui.model().selectBone(arm));
        gui.focusView();
        gui.key(KeyEvent.VK_H);
        gui.waitFor("the heat map is on", () -> gui.window.view().showWeights(), 3_000);
        float[] heat = GuiDriver.get(() -> gui.window.view().heatMap().clone());
        float[] w = GuiDriver.get(() -> {
            float[] r = new float[gui.model().mesh().vertexCount()];
            for (int v = 0; v < r.length; v++) {
                r[v] = gui.model().character().weights().get(v, arm);
            }
            return r;
        });
        int strong = 0, weak = 0;
        for (int v = 0; v < w.length; v++) {
            assertEquals(0.25f + 0.5f * w[v], heat[4 * v + 3], 1e-5f, "alpha follows the weight");
            if (w[v] > 0.6f) {
                strong++;
                assertTrue(heat[4 * v] > heat[4 * v + 2], "heavy weights are red");
            } else if (w[v] < 0.01f) {
                weak++;
                assertTrue(heat[4 * v + 2] > heat[4 * v], "light weights are blue");
            }
        }
        assertTrue(strong > 10 && weak > 100, strong + " strong, " + weak + " weak");
        gui.screenshot("10-heat-map-upper_arm_l");
    }

    @Test
    @Order(2)
    void wireframeShowsTheMesh() {
        gui.key(KeyEvent.VK_W);
        gui.waitFor("the wireframe is on", () -> gui.window.view().showWireframe(), 3_000);
        gui.key(KeyEvent.VK_H);
        gui.waitFor("the heat map is off", () -> !gui.window.view().showWeights(), 3_000);
        GuiDriver.on(() -> gui.window.view().zoom(2.2));
        gui.screenshot("11-wireframe-zoomed");
        GuiDriver.on(() -> gui.window.view().fitPicture());
        gui.key(KeyEvent.VK_W);
    }

    @Test
    @Order(3)
    void theWeightBrushPaintsTheSelectedBone() {
        int arm = bone("upper_arm_l");
        GuiDriver.on(() -> gui.model().selectBone(arm));
        gui.key(KeyEvent.VK_P);
        gui.waitFor("the brush is the tool", () -> gui.window.view().tool().id().equals("paint-weights"), 3_000);
        gui.key(KeyEvent.VK_H);
        float[] seg = GuiDriver.get(() -> gui.model().display().segments().clone());
        int spine = bone("spine");
        // Paint from the shoulder down the torso side: the arm takes those vertices over.
        Point a = gui.screenOf(seg[4 * arm], seg[4 * arm + 1] + 20);
        Point b = gui.screenOf(seg[4 * arm] + 20, (seg[4 * spine + 1] + seg[4 * spine + 3]) / 2);
        gui.drag(a, b, 15);
        assertTrue(GuiDriver.get(() -> gui.model().binding().hasPaintedWeights()), "painted");
        assertEquals("Undo Paint weights of upper_arm_l", GuiDriver.get(() -> gui.model().undoName()));
        gui.screenshot("12-weights-painted");
        gui.key(KeyEvent.VK_H);
        gui.key(KeyEvent.VK_Q);
    }

    /** Runs an action later (it opens a modal dialog) and returns the dialog once it shows. */
    private JDialog openDialog(String actionId, String title) {
        SwingUtilities.invokeLater(() -> gui.window.action(actionId).perform());
        return waitForDialog(title);
    }

    private JDialog waitForDialog(String title) {
        return gui.waitForDialog(title);
    }

    private void waitClosed(JDialog d) {
        gui.waitFor("the dialog closes", () -> !d.isShowing(), 5_000);
        gui.idle();
    }

    @Test
    @Order(4)
    void exportAnimationIsOneDialog() {
        GuiDriver.on(() -> gui.window.setPrompts(real));
        JDialog d = openDialog("file.exportAnimation", "Export animation");
        gui.screenshot("13-export-animation-dialog");
        gui.key(KeyEvent.VK_ESCAPE);
        waitClosed(d);
        assertTrue(gui.prompts.failures.isEmpty());
    }

    @Test
    @Order(5)
    void exportPngAsksForAFileWithOptions() {
        GuiDriver.on(() -> gui.window.setPrompts(real));
        JDialog d = openDialog("file.exportPng", "Export PNG");
        assertNotNull(GuiDriver.get(() -> findText(d, "Draw bones")), "the options accessory");
        gui.screenshot("14-export-png-dialog");
        gui.key(KeyEvent.VK_ESCAPE);
        waitClosed(d);
    }

    @Test
    @Order(6)
    void failuresAreReportedInADialogNamingTheFile() {
        SwingUtilities.invokeLater(() -> real.failed("Import Picture", new InputException(dir.resolve("hero.png"),
                "corrupt or truncated picture (Error reading PNG metadata)")));
        JDialog d = waitForDialog("Import Picture failed");
        gui.screenshot("15-error-dialog");
        gui.key(KeyEvent.VK_ENTER);
        waitClosed(d);
    }

    @Test
    @Order(7)
    void quittingWithChangesAsks() {
        GuiDriver.on(() -> gui.window.setPrompts(real));
        assertTrue(GuiDriver.get(() -> gui.model().isDirty()));
        JDialog d = openDialog("file.quit", "Unsaved changes");
        gui.screenshot("16-unsaved-changes");
        gui.key(KeyEvent.VK_ESCAPE);
        waitClosed(d);
        assertTrue(GuiDriver.get(() -> gui.window.isDisplayable()), "Escape cancels");
    }

    @Test
    @Order(8)
    void theProgressDialogCancelsAnExport() throws Exception {
        Path frames = dir.resolve("many");
        gui.prompts.answer(new Prompts.AnimationRequest(frames, "f", 400, ExportCommands.CURRENT_POSE, "jump",
                new ExportOptions(1, true, true)));
        JDialog d = openDialog("file.exportAnimation", "Exporting animation");
        gui.waitFor("a few frames are written", () -> countWritten(frames) >= 3, 20_000);
        gui.screenshot("17-export-progress");
        JButton cancel = (JButton) GuiDriver.get(() -> EditorWindow.findByName(d.getContentPane(), "export.cancel"));
        gui.click(cancel);
        if (!gui.poll(() -> !cancel.isEnabled(), 3_000)) {
            // under a busy machine with no window manager the Robot's click can land before the
            // dialog is ready for input; press the same button through Swing then
            GuiDriver.on(cancel::doClick);
        }
        gui.waitFor("the click reaches Cancel", () -> !cancel.isEnabled(), 5_000);
        gui.waitFor("the export stops", () -> !d.isShowing(), 20_000);
        gui.idle();
        assertEquals(0, count(frames), "a cancelled export leaves no partial frames");
        assertEquals(0, countWritten(frames), "nor its temporary folder");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    @Test
    @Order(9)
    void quickStartExplainsTheWorkflow() {
        GuiDriver.on(() -> gui.window.setPrompts(real));
        JDialog d = openDialog("help.quickStart", "Quick start");
        gui.screenshot("18-quick-start");
        gui.key(KeyEvent.VK_ENTER);
        waitClosed(d);
    }

    /** Right after a bone is clicked in the list, the list has the focus; the editor's keys must still work. */
    @Test
    @Order(10)
    void theBoneListLeavesTheKeysToTheEditor() {
        GuiDriver.on(() -> gui.model().setMode(Mode.POSE));
        javax.swing.JList<?> list = (javax.swing.JList<?>) GuiDriver.get(() -> EditorWindow.findByName(gui.window, "bones.list"));
        assertNotNull(list);
        int head = bone("head");
        java.awt.Rectangle cell = GuiDriver.get(() -> list.getCellBounds(head, head));
        Point p = GuiDriver.get(() -> {
            Point o = list.getLocationOnScreen();
            return new Point(o.x + cell.x + cell.width / 2, o.y + cell.y + cell.height / 2);
        });
        gui.click(p);
        if (!gui.poll(list::isFocusOwner, 3_000)) {
            // no window manager: the window may not have been re-activated after the last dialog
            GuiDriver.on(() -> {
                gui.window.toFront();
                list.requestFocusInWindow();
            });
        }
        gui.waitFor("the list has the focus", list::isFocusOwner, 5_000);
        assertEquals(head, GuiDriver.get(() -> gui.model().selectedBone()));
        double before = GuiDriver.get(() -> gui.model().pose().rotation(head));
        gui.key(KeyEvent.VK_LEFT);
        gui.key(KeyEvent.VK_UP);
        // On a busy machine the two key events can still be queued: wait for them before checking.
        gui.poll(() -> Math.toDegrees(gui.model().pose().rotation(head) - before) > 1.5, 3_000);
        assertEquals(head, GuiDriver.get(() -> gui.model().selectedBone()), "Up turns the bone, it does not select the one above");
        assertEquals(2, Math.toDegrees(GuiDriver.get(() -> gui.model().pose().rotation(head)) - before), 1e-6,
                "Left and Up each turn the selected bone by 1 degree");
        boolean heat = GuiDriver.get(() -> gui.window.view().showWeights());
        gui.key(KeyEvent.VK_H);
        gui.waitFor("H toggles the heat map", () -> gui.window.view().showWeights() != heat, 3_000);
        assertEquals(head, GuiDriver.get(() -> gui.model().selectedBone()), "H does not jump to hand_l");
        gui.key(KeyEvent.VK_H);
        gui.key(KeyEvent.VK_PAGE_DOWN);
        // The key event can still be queued on a busy machine: wait for it before checking.
        gui.poll(() -> gui.model().selectedBone() == head + 1, 3_000);
        assertEquals(head + 1, GuiDriver.get(() -> gui.model().selectedBone()), "Page Down selects the next bone");
    }

    /** Frames written so far, also inside the export's hidden temporary folder. */
    private static long countWritten(Path folder) {
        if (!Files.isDirectory(folder)) {
            return 0;
        }
        try (Stream<Path> s = Files.walk(folder)) {
            return s.filter(p -> p.toString().endsWith(".png")).count();
        } catch (java.io.IOException | java.io.UncheckedIOException e) {
            return 0;
        }
    }

    private static long count(Path folder) {
        if (!Files.isDirectory(folder)) {
            return 0;
        }
        try (Stream<Path> s = Files.list(folder)) {
            return s.filter(p -> p.toString().endsWith(".png")).count();
        } catch (java.io.IOException e) {
            return 0;
        }
    }

    private static Component findText(Component root, String text) {
        if (root instanceof javax.swing.AbstractButton b && text.equals(b.getText())) {
            return root;
        }
        if (root instanceof java.awt.Container c) {
            for (Component ch : c.getComponents()) {
                Component f = findText(ch, text);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }
}
