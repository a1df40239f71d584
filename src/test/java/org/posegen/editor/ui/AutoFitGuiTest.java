package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.PictureIO;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonEdits;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skeleton.fit.FitResult;

/**
 * The automatic fit in the editor: a foreign picture imported gets the fitted joints, with the
 * unsure ones drawn red on screen; Ctrl+F fits again and Ctrl+Z undoes it; a JPEG gets the notice
 * that it has no transparent background and its background removed.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class AutoFitGuiTest extends ScriptedWindowGuiTest {
    @TempDir
    static Path dir;

    @Test
    @Order(1)
    void aForeignPictureImportedGetsTheFittedJointsAndTheUnsureOnesAreRed() throws Exception {
        Path kid = Files.copy(Path.of("src/test/resources/fit/kid.png"), dir.resolve("kid.png"));
        FitResult fit = BipedFit.fit(PictureIO.read(kid));
        gui.prompts.answer(kid);
        gui.perform("file.import");
        gui.awaitBound();
        assertEquals(java.util.List.of(), gui.prompts.failures);
        assertJointsAre(Biped.joints(fit.rig()), GuiDriver.get(() -> gui.model().rig()));
        GuiDriver.on(() -> gui.window.view().fitPicture());
        gui.idle();
        gui.robot.mouseMove(5, 5); // no hover over the points
        gui.screenshot("fit-10-kid-imported");
        int red = 0, yellow = 0;
        double[] j = Biped.joints(fit.rig());
        for (int i = 0; i < Biped.JOINT_COUNT; i++) {
            if (tooClose(j, i)) {
                continue; // a neighbour's square covers it
            }
            Color c = gui.robot.getPixelColor(gui.screenOf(j[2 * i], j[2 * i + 1]).x, gui.screenOf(j[2 * i], j[2 * i + 1]).y);
            boolean unsure = fit.confidence(i) < FitResult.UNSURE;
            if (unsure) {
                assertTrue(c.getRed() > 200 && c.getGreen() < 110 && c.getBlue() < 110, Biped.JOINTS.get(i) + " should be red: " + c);
                red++;
            } else {
                assertTrue(c.getRed() > 200 && c.getGreen() > 180 && c.getBlue() < 130, Biped.JOINTS.get(i) + " should be yellow: " + c);
                yellow++;
            }
        }
        assertTrue(red > 0 && yellow > 0, red + " red, " + yellow + " yellow");
        gui.waitFor("the notice names the joints to check", () -> gui.window.statusBar().hintText().contains("Check the "), 5_000);
    }

    @Test
    @Order(2)
    void ctrlFFitsAgainAsOneStepAndCtrlZUndoesIt() {
        SkeletonData fitted = GuiDriver.get(() -> gui.model().rig());
        SkeletonData moved = SkeletonEdits.placeOver(fitted, new double[]{0, 0, 320, 414}, new double[]{40, 30, 300, 400});
        GuiDriver.on(() -> gui.model().rigOperations().replaceRig(moved, "Moved"));
        gui.focusView();
        gui.key(KeyEvent.VK_F, KeyEvent.VK_CONTROL);
        gui.waitFor("Auto-fit done", () -> gui.model().undoName().equals("Undo Auto-fit"), 5_000);
        assertJointsAre(Biped.joints(fitted), GuiDriver.get(() -> gui.model().rig()));
        gui.key(KeyEvent.VK_Z, KeyEvent.VK_CONTROL);
        assertJointsAre(Biped.joints(moved), GuiDriver.get(() -> gui.model().rig()));
        assertEquals("Undo Moved", GuiDriver.get(() -> gui.model().undoName()));
    }

    @Test
    @Order(3)
    void aJpegGetsTheNoticeAndItsBackgroundRemoved() throws Exception {
        Path jpeg = org.posegen.testutil.TestPictures.kidOnWhiteJpeg(dir.resolve("kid-photo.jpg"));
        gui.prompts.answer(jpeg).answer(true).answer(32);
        gui.perform("file.import");
        gui.awaitBound();
        assertEquals(java.util.List.of(), gui.prompts.failures);
        assertTrue(gui.prompts.answers.isEmpty(), "asked to remove the background, and previewed it");
        assertEquals("Undo Remove background", GuiDriver.get(() -> gui.model().undoName()));
        assertEquals(dir.resolve("kid-photo-transparent.png").toAbsolutePath(),
                GuiDriver.get(() -> gui.model().document().picturePath()));
        assertEquals(0, GuiDriver.get(() -> gui.model().picture().getRGB(1, 1)) >>> 24, "the corner is transparent");
        double[] want = Biped.joints(BipedFit.fit(PictureIO.read(dir.resolve("kid-photo-transparent.png"))).rig());
        assertJointsAre(want, GuiDriver.get(() -> gui.model().rig()));
        gui.screenshot("fit-20-jpeg-background-removed");
        GuiDriver.on(() -> gui.model().undo());
        gui.idle();
        assertEquals(jpeg.toAbsolutePath(), GuiDriver.get(() -> gui.model().document().picturePath()));
        assertFalse(GuiDriver.get(() -> org.posegen.picture.FlatBackground.hasTransparency(gui.model().picture())));
    }

    @Test
    @Order(4)
    void aPictureTheFitRefusesIsPlacedWithADialogSayingWhy() throws Exception {
        BufferedImage square = new BufferedImage(300, 300, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = square.createGraphics();
        g.setColor(Color.ORANGE);
        g.fillRect(60, 60, 180, 180);
        g.dispose();
        Path file = dir.resolve("square.png");
        ImageIO.write(square, "png", file.toFile());
        gui.prompts.answer(file);
        gui.perform("file.import");
        assertEquals(1, gui.prompts.messages.size(), gui.prompts.messages.toString());
        assertTrue(gui.prompts.messages.get(0).startsWith("Import picture: Could not fit the skeleton automatically (no recognisable biped"),
                gui.prompts.messages.get(0));
        gui.perform("skeleton.autoFit");
        assertTrue(gui.prompts.messages.get(1).startsWith("Auto-fit: The skeleton cannot be fitted to this picture: no recognisable biped"),
                gui.prompts.messages.get(1));
        assertEquals("Undo Import picture square.png", GuiDriver.get(() -> gui.model().undoName()));
    }

    /** Whether another joint lies within 8 picture pixels (its control point square would overlap). */
    private static boolean tooClose(double[] j, int i) {
        for (int k = 0; k < Biped.JOINT_COUNT; k++) {
            if (k != i && Math.hypot(j[2 * k] - j[2 * i], j[2 * k + 1] - j[2 * i + 1]) < 8) {
                return true;
            }
        }
        return false;
    }

    private static void assertJointsAre(double[] want, SkeletonData rig) {
        double[] got = Biped.joints(rig);
        for (int i = 0; i < want.length; i++) {
            assertEquals(want[i], got[i], 1e-6, Biped.JOINTS.get(i / 2));
        }
    }
}
