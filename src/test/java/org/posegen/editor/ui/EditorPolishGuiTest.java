package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.editor.ExportOptions;
import org.posegen.editor.document.Mode;
import org.posegen.render.RenderStyle;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;
import org.posegen.skinning.WeightBrush;
import org.posegen.testutil.TestRigs;

/**
 * Where file dialogs start, the hints after opening a picture, the notice when painted weights go
 * out of use, the weight brush keeping its place, its outline under the mouse and the weight shown
 * there.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class EditorPolishGuiTest extends ScriptedWindowGuiTest {
    @TempDir
    static Path dir;
    private final Path home = Path.of(System.getProperty("user.home")).toAbsolutePath();

    private Path lastOffered() {
        return gui.prompts.offered.get(gui.prompts.offered.size() - 1);
    }

    private String hint() {
        return GuiDriver.get(() -> gui.window.statusBar().hintText());
    }

    private int bone(String n) {
        return GuiDriver.get(() -> gui.model().rig().indexOf(n));
    }

    @Test
    @Order(1)
    void dialogsStartInTheLastFolderOfTheirKindElseTheProjectsElseHome() throws Exception {
        // Nothing used yet, never saved: home, not Posegen's asset folder the picture is in.
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportPng");
        assertEquals(home, lastOffered().getParent());
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.saveRig");
        assertEquals(home, lastOffered().getParent());
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportAnimation");
        assertEquals(home, lastOffered().getParent(), "a new frames folder in home: " + lastOffered());

        // A PNG exported somewhere: the next PNG and the animation start there.
        Path out = Files.createDirectories(dir.resolve("out"));
        gui.prompts.answer(new Prompts.PngRequest(out.resolve("a.png"), new ExportOptions(1, false, false)));
        gui.perform("file.exportPng");
        assertTrue(Files.exists(out.resolve("a.png")));
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportPng");
        assertEquals(out, lastOffered().getParent());
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportAnimation");
        assertEquals(out, lastOffered(), "the animation remembers the last PNG export's folder");

        // Saved as a project: kinds not used yet start next to it.
        Path projects = Files.createDirectories(dir.resolve("projects"));
        gui.prompts.answer(projects.resolve("hero.posegen"));
        gui.perform("file.saveAs");
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.saveRig");
        assertEquals(projects, lastOffered().getParent());
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.exportPng");
        assertEquals(out, lastOffered().getParent(), "exports keep their own last folder");
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.import");
        assertEquals(projects, lastOffered(), "no picture imported yet: the project's folder");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    @Test
    @Order(2)
    void theHintAfterImportingTellsThatTheBindingFollows() throws Exception {
        Path pics = Files.createDirectories(dir.resolve("pictures"));
        Path pic = pics.resolve("biped.png");
        ImageIO.write(TestRigs.pictureOf(TestRigs.biped(), 400, 500), "png", pic.toFile());
        gui.prompts.answer(pic);
        gui.perform("file.import");
        String h = hint();
        assertTrue(h.contains("Imported biped.png (400x500): ") && h.contains("the binding follows automatically")
                && h.contains("pick a pose or rotate bones") && !h.contains("Auto skinning"), h);
        gui.awaitBound();
        gui.screenshot("30-imported-hint");
        gui.prompts.answer(ScriptedPrompts.NONE);
        gui.perform("file.import");
        assertEquals(pics, lastOffered(), "the next import starts where the last picture came from");
        // Back to the default character for the rest.
        GuiDriver.on(() -> gui.model().undo());
        gui.awaitBound();
    }

    @Test
    @Order(3)
    void theBrushStaysTheToolWhenMethodOrBlendingChange() {
        int arm = bone("upper_arm_l");
        GuiDriver.on(() -> gui.model().selectBone(arm));
        gui.perform("tool.paint");
        assertEquals("paint-weights", GuiDriver.get(() -> gui.window.view().tool().id()));
        gui.perform("skin.contour");
        gui.awaitBound();
        assertEquals(SkinningMethod.CONTOUR, GuiDriver.get(() -> gui.model().settings().method()));
        assertEquals("paint-weights", GuiDriver.get(() -> gui.window.view().tool().id()), "method changed: brush kept");
        gui.perform("skin.rigid");
        assertEquals(BlendMode.RIGID, GuiDriver.get(() -> gui.model().settings().blend()));
        assertEquals("paint-weights", GuiDriver.get(() -> gui.window.view().tool().id()), "blending changed: brush kept");
        gui.perform("skin.linear");
        gui.perform("skin.gaussian");
        gui.awaitBound();
        assertEquals("paint-weights", GuiDriver.get(() -> gui.window.view().tool().id()));
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
    }

    @Test
    @Order(4)
    void discardingPaintedWeightsIsToldAndUndoBringsThemBack() {
        int lower = bone("lower_arm_r");
        float[] painted = GuiDriver.get(() -> {
            float[] seg = gui.model().display().segments();
            gui.model().gestures().beginPaint(lower, WeightBrush.Mode.ADD);
            gui.model().gestures().paintDab(seg[4 * lower + 2], seg[4 * lower + 3], 30, 0.9);
            gui.model().gestures().endPaint();
            return gui.model().character().weights().values().clone();
        });
        GuiDriver.on(() -> gui.window.commands().skeleton().setReach(bone("spine"), 1.8));
        gui.idle();
        String h = hint();
        assertTrue(h.startsWith("Painted weights replaced by a new gaussian bind; Undo restores them"), h);
        assertTrue(h.contains("Reach of spine set"), "the command's own message follows: " + h);
        gui.awaitBound();
        assertFalse(GuiDriver.get(() -> gui.model().binding().hasPaintedWeights()));
        gui.screenshot("31-painted-weights-replaced");
        gui.perform("edit.undo");
        assertEquals("Painted weights restored", hint());
        gui.awaitBound();
        assertTrue(GuiDriver.get(() -> gui.model().binding().hasPaintedWeights()));
        org.junit.jupiter.api.Assertions.assertArrayEquals(painted,
                GuiDriver.get(() -> gui.model().character().weights().values().clone()));
    }

    @Test
    @Order(5)
    void theBrushShowsItsOutlineAndTheWeightUnderTheMouse() {
        int arm = bone("upper_arm_l");
        GuiDriver.on(() -> gui.model().selectBone(arm));
        assertEquals("paint-weights", GuiDriver.get(() -> gui.window.view().tool().id()));
        float[] seg = GuiDriver.get(() -> gui.model().display().segments().clone());
        double mx = (seg[4 * arm] + seg[4 * arm + 2]) / 2, my = (seg[4 * arm + 1] + seg[4 * arm + 3]) / 2;
        Point p = gui.screenOf(mx, my);
        gui.robot.mouseMove(p.x, p.y);
        gui.waitFor("the brush outline shows", () -> gui.window.view().style().hasBrushCircle(), 5_000);
        checkCircle(p);
        String w = GuiDriver.get(() -> gui.window.statusBar().weightText());
        assertTrue(w.startsWith("Weight here: "), w);
        double expected = GuiDriver.get(() -> gui.model().binding().weightAt(gui.window.view().pointerPictureX(),
                gui.window.view().pointerPictureY(), arm));
        assertEquals(String.format(java.util.Locale.ROOT, "Weight here: %.2f", expected), w);
        assertTrue(expected > 0.5, "the middle of the upper arm is mostly the upper arm's: " + expected);
        gui.screenshot("32-brush-outline-and-weight");

        GuiDriver.on(() -> gui.window.view().zoom(2));
        gui.robot.mouseMove(p.x + 1, p.y);
        gui.idle();
        checkCircle(new Point(p.x + 1, p.y));
        gui.screenshot("33-brush-outline-zoomed");
        GuiDriver.on(() -> gui.window.view().fitPicture());

        gui.perform("tool.rotateCcw");
        gui.robot.mouseMove(p.x, p.y + 1);
        gui.idle();
        assertFalse(GuiDriver.get(() -> gui.window.view().style().hasBrushCircle()), "only with the brush");
        assertEquals("", GuiDriver.get(() -> gui.window.statusBar().weightText()));
    }

    /** The outline is at the mouse, with the brush's radius in screen pixels, so in picture pixels radius / zoom. */
    private void checkCircle(Point screen) {
        gui.idle();
        RenderStyle s = GuiDriver.get(() -> gui.window.view().style().copy());
        double scale = GuiDriver.get(() -> gui.window.view().camera().scale());
        double radius = GuiDriver.get(() -> gui.window.commands().brushTool.settings().radiusPx());
        assertEquals(radius / scale, s.brushCircleRadius(), 1e-3);
        Point at = gui.screenOf(s.brushCircleX(), s.brushCircleY());
        assertTrue(Math.abs(at.x - screen.x) <= 1 && Math.abs(at.y - screen.y) <= 1, at + " vs mouse " + screen);
    }
}
