package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Point;
import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.Transferable;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.TransferHandler;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.editor.EditorSession;
import org.posegen.editor.ExportOptions;
import org.posegen.skeleton.Joints;
import org.posegen.editor.document.Mode;
import org.posegen.io.PictureIO;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.OffscreenRenderer;
import org.posegen.render.RenderStyle;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.TestRigs;

/**
 * The thesis's whole scenario against a real editor window under a (virtual) display: start on the
 * default character, import a picture, drag a joint, run auto skinning, drag a bone to rotate it,
 * load a stored pose, undo, export a PNG and an animation, save and reopen the project, bad input,
 * drag and drop, quit. Mouse and keyboard go through java.awt.Robot; file dialogs are answered by
 * {@link ScriptedPrompts}. Screenshots of each state are saved (see {@link GuiDriver}).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class EditorWorkflowGuiTest {
    @TempDir
    static Path dir;
    private GuiDriver gui;
    private Path picture;
    private double[] afterDrag;
    private String previousUserPoses;

    @BeforeAll
    void start() throws Exception {
        previousUserPoses = System.getProperty("posegen.userPoses");
        System.setProperty("posegen.userPoses", dir.resolve("user-poses").toString());
        picture = dir.resolve("biped.png");
        ImageIO.write(TestRigs.pictureOf(TestRigs.biped(), 400, 500), "png", picture.toFile());
        if (GuiDriver.available()) {
            gui = GuiDriver.open(EditorApp::defaultDocument, Mode.POSE);
        }
    }

    @AfterAll
    void stop() {
        if (gui != null) {
            gui.close();
        }
        if (previousUserPoses == null) {
            System.clearProperty("posegen.userPoses");
        } else {
            System.setProperty("posegen.userPoses", previousUserPoses);
        }
    }

    @org.junit.jupiter.api.BeforeEach
    void forgetEarlierFailures() {
        GuiDriver.requireDisplay();
        gui.prompts.failures.clear();
    }

    private EditorSession model() {
        return gui.model();
    }

    private int bone(String name) {
        return GuiDriver.get(() -> model().rig().indexOf(name));
    }

    private double angleDeg(String name) {
        int b = bone(name);
        return GuiDriver.get(() -> Math.toDegrees(model().display().angle(b)));
    }

    private Component named(String name) {
        Component c = GuiDriver.get(() -> EditorWindow.findByName(gui.window, name));
        assertNotNull(c, "no component named " + name);
        return c;
    }

    @Test
    @Order(1)
    void startsOnTheDefaultCharacterBoundAndReadyToPose() {
        assertTrue(GuiDriver.get(() -> model().isBound()));
        assertEquals(Mode.POSE, GuiDriver.get(() -> model().mode()));
        assertEquals(19, GuiDriver.get(() -> model().rig().boneCount()));
        assertEquals("rotate-ccw", GuiDriver.get(() -> gui.window.view().tool().id()));
        assertFalse(GuiDriver.get(() -> gui.window.getTitle()).endsWith("*"));
        // Every action has its own keyboard shortcut (stored poses beyond the ninth aside).
        java.util.Map<javax.swing.KeyStroke, String> seen = new java.util.HashMap<>();
        GuiDriver.get(() -> gui.window.actions()).forEach((id, a) -> {
            javax.swing.KeyStroke k = (javax.swing.KeyStroke) a.getValue(javax.swing.Action.ACCELERATOR_KEY);
            assertNotNull(k, "no shortcut for " + id);
            String other = seen.put(k, id);
            assertEquals(null, other, id + " and " + other + " share " + k);
        });
        gui.screenshot("01-start-default-character");
    }

    @Test
    @Order(2)
    void importingAPicturePlacesTheBipedOverIt() {
        gui.prompts.answer(picture);
        gui.perform("file.import");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        assertEquals(400, GuiDriver.get(() -> model().picture().getWidth()));
        assertEquals(Mode.FIT, GuiDriver.get(() -> model().mode()));
        assertEquals("move", GuiDriver.get(() -> gui.window.view().tool().id()));
        double[] bounds = GuiDriver.get(() -> model().rig().bounds());
        double[] box = org.posegen.editor.PictureBounds.opaqueBox(GuiDriver.get(() -> model().picture()));
        assertTrue(bounds[0] >= box[0] - 1 && bounds[2] <= box[2] + 1 && bounds[1] >= box[1] - 1 && bounds[3] <= box[3] + 1,
                "the skeleton lies over the opaque area");
        assertTrue(GuiDriver.get(() -> gui.window.getTitle()).endsWith("*"), "unsaved changes show in the title");
        gui.screenshot("02-imported-picture-fitting");

        // The rig drawn into the test picture fits it exactly: load it as a rig file.
        Path rig = dir.resolve("biped.rig.json");
        org.posegen.io.RigIO.write(rig, TestRigs.biped());
        gui.prompts.answer(rig);
        gui.perform("file.loadRig");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        assertEquals("Undo Load rig biped.rig.json", GuiDriver.get(() -> model().undoName()));
        assertEquals(TestRigs.biped().bone(8), GuiDriver.get(() -> model().rig().bone(8)));
    }

    @Test
    @Order(3)
    void draggingAJointWithTheMouseMovesEveryBoneEndThere() {
        int upper = bone("upper_arm_l");
        int lower = bone("lower_arm_l");
        Joints joints = GuiDriver.get(() -> model().joints());
        int elbow = joints.jointOf(upper, true);
        assertEquals(elbow, joints.jointOf(lower, false), "the elbow is one joint");
        double x = joints.x(elbow), y = joints.y(elbow);
        double scale = GuiDriver.get(() -> gui.window.view().camera().scale());
        Point from = gui.screenOf(x, y);
        gui.drag(from, new Point(from.x + 30, from.y + 40), 12);

        double ex = x + 30 / scale, ey = y + 40 / scale;
        double tol = 1.5 / scale + 0.1;
        assertEquals(ex, GuiDriver.get(() -> model().rig().bone(upper).endX()), tol);
        assertEquals(ey, GuiDriver.get(() -> model().rig().bone(upper).endY()), tol);
        assertEquals(GuiDriver.get(() -> model().rig().bone(upper).endX()), GuiDriver.get(() -> model().rig().bone(lower).startX()), 0,
                "the joint does not tear");
        assertEquals(GuiDriver.get(() -> model().rig().bone(upper).endY()), GuiDriver.get(() -> model().rig().bone(lower).startY()), 0);
        assertEquals("Undo Move joint (start of lower_arm_l)", GuiDriver.get(() -> model().undoName()));
        assertEquals(upper, GuiDriver.get(() -> model().rig().indexOf("upper_arm_l")));
        gui.screenshot("03-joint-dragged");
    }

    @Test
    @Order(4)
    void autoSkinningBindsAndSwitchesToPosing() {
        gui.click(named("skin.auto"));
        gui.awaitBound();
        assertEquals(Mode.POSE, GuiDriver.get(() -> model().mode()));
        assertEquals("rotate-ccw", GuiDriver.get(() -> gui.window.view().tool().id()));
        RiggedCharacter c = GuiDriver.get(() -> model().character());
        assertSame(GuiDriver.get(() -> model().rig()), c.rig(), "bound to the fitted rig");
        gui.screenshot("04-bound-ready-to-pose");
    }

    @Test
    @Order(5)
    void draggingABoneRotatesItLive() {
        int arm = bone("upper_arm_r");
        float[] seg = GuiDriver.get(() -> model().display().segments().clone());
        float[] rest = GuiDriver.get(() -> model().positions().clone());
        double before = angleDeg("upper_arm_r");
        double child = angleDeg("hand_r");
        Point s = gui.screenOf(seg[4 * arm], seg[4 * arm + 1]);
        Point e = gui.screenOf(seg[4 * arm + 2], seg[4 * arm + 3]);
        double r = 0.6 * s.distance(e);
        double a0 = Math.atan2(e.y - s.y, e.x - s.x);
        gui.dragArc(s, r, a0, a0 - Math.toRadians(40), 20); // screen y is down: minus is counter-clockwise

        double turned = Math.toDegrees(org.posegen.math.Angles.shortestRotation(Math.toRadians(before),
                Math.toRadians(angleDeg("upper_arm_r"))));
        assertEquals(40, turned, 3, "followed the mouse");
        double childTurned = Math.toDegrees(org.posegen.math.Angles.shortestRotation(Math.toRadians(child),
                Math.toRadians(angleDeg("hand_r"))));
        assertEquals(turned, childTurned, 0.01, "the children follow");
        assertTrue(GuiDriver.get(() -> model().undoName()).startsWith("Undo Rotate upper_arm_r by "));
        float[] posed = GuiDriver.get(() -> model().positions().clone());
        int moved = 0;
        for (int i = 0; i < rest.length; i += 2) {
            if (Math.hypot(posed[i] - rest[i], posed[i + 1] - rest[i + 1]) > 5) {
                moved++;
            }
        }
        assertTrue(moved > 20, "the picture deforms with the arm (" + moved + " vertices moved)");
        afterDrag = GuiDriver.get(() -> model().pose().toArray());
        gui.screenshot("05-bone-rotated-by-drag");
    }

    @Test
    @Order(6)
    void aStoredPoseButtonAnimatesIntoThePose() {
        gui.click(named("pose.wave"));
        // the click may not have started the tween yet: wait for the pose edit and for the tween to end
        gui.waitFor("the tween ends", () -> "Undo Load pose wave".equals(model().undoName())
                && !gui.window.commands().pose().animator().isRunning(), 5_000);
        gui.idle();
        assertEquals(40, angleDeg("upper_arm_r"), 0.01);
        assertEquals(95, angleDeg("lower_arm_r"), 0.01);
        assertEquals(100, angleDeg("hand_r"), 0.01);
        assertEquals(84, angleDeg("head"), 0.01);
        assertEquals("Undo Load pose wave", GuiDriver.get(() -> model().undoName()));
        gui.screenshot("06-stored-pose-wave");
    }

    @Test
    @Order(7)
    void ctrlZUndoesThePose() {
        gui.focusView();
        gui.key(KeyEvent.VK_Z, KeyEvent.VK_CONTROL);
        gui.waitFor("Ctrl+Z undoes the pose", () -> model().undoName().startsWith("Undo Rotate"), 3_000);
        double[] r = GuiDriver.get(() -> model().pose().toArray());
        for (int b = 0; b < r.length; b++) {
            assertEquals(afterDrag[b], r[b], 1e-9, "bone " + b);
        }
        gui.key(KeyEvent.VK_Y, KeyEvent.VK_CONTROL);
        gui.waitFor("Ctrl+Y redoes", () -> model().undoName().equals("Undo Load pose wave"), 3_000);
        assertEquals(40, angleDeg("upper_arm_r"), 0.01, "Ctrl+Y redoes");
        gui.key(KeyEvent.VK_Z, KeyEvent.VK_CONTROL);
        gui.waitFor("Ctrl+Z undoes again", () -> model().undoName().startsWith("Undo Rotate"), 3_000);
        gui.screenshot("07-after-undo");
    }

    @Test
    @Order(8)
    void arrowKeysTurnTheSelectedBone() {
        int hand = bone("hand_r");
        GuiDriver.on(() -> model().selectBone(hand));
        gui.focusView();
        double a = angleDeg("hand_r");
        gui.key(KeyEvent.VK_LEFT);
        gui.waitFor("Left turns the bone", () -> Math.abs(Math.toDegrees(model().display().angle(hand)) - a) > 0.5, 3_000);
        assertEquals(a + 1, angleDeg("hand_r"), 1e-3, "Left: 1 degree counter-clockwise");
        gui.key(KeyEvent.VK_RIGHT, KeyEvent.VK_SHIFT);
        gui.waitFor("Shift+Right turns the bone", () -> Math.toDegrees(model().display().angle(hand)) < a - 1, 3_000);
        assertEquals(a - 9, angleDeg("hand_r"), 1e-3, "Shift+Right: 10 degrees clockwise");
        assertEquals("Undo Rotate hand_r by -9°", GuiDriver.get(() -> model().undoName()), "key turns merge");
        gui.key(KeyEvent.VK_Z, KeyEvent.VK_CONTROL);
        gui.waitFor("Ctrl+Z undoes the turns", () -> Math.abs(Math.toDegrees(model().display().angle(hand)) - a) < 1e-3, 3_000);
        // Plain-letter shortcuts switch tools, but not while typing in a text field.
        gui.key(KeyEvent.VK_M);
        gui.waitFor("M chooses the move tool", () -> gui.window.view().tool().id().equals("move"), 3_000);
        gui.key(KeyEvent.VK_Q);
        gui.waitFor("Q chooses the rotate tool", () -> gui.window.view().tool().id().equals("rotate-ccw"), 3_000);
        Component name = named("bone.name");
        gui.click(name);
        gui.key(KeyEvent.VK_END);
        gui.key(KeyEvent.VK_M);
        assertEquals("rotate-ccw", GuiDriver.get(() -> gui.window.view().tool().id()), "typing 'm' in the name field");
        gui.key(KeyEvent.VK_ENTER);
        gui.waitFor("Enter renames the bone", () -> model().rig().bone(hand).name().equals("hand_rm"), 3_000);
        gui.focusView();
        gui.key(KeyEvent.VK_Z, KeyEvent.VK_CONTROL);
        gui.waitFor("Ctrl+Z undoes the rename", () -> model().rig().bone(hand).name().equals("hand_r"), 3_000);
    }

    @Test
    @Order(9)
    void exportPngWritesThePosedCharacterOnTransparency() throws Exception {
        gui.click(named("pose.wave"));
        // the click may not have started the tween yet: wait for the pose edit and for the tween to end
        gui.waitFor("the tween ends", () -> "Undo Load pose wave".equals(model().undoName())
                && !gui.window.commands().pose().animator().isRunning(), 5_000);
        Path png = dir.resolve("posed.png");
        gui.prompts.answer(new Prompts.PngRequest(png, new ExportOptions(1, false, false)));
        gui.perform("file.exportPng");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        BufferedImage out = PictureIO.read(png);
        assertEquals(400, out.getWidth());
        assertEquals(500, out.getHeight());
        for (int[] c : new int[][]{{0, 0}, {399, 0}, {0, 499}, {399, 499}}) {
            assertEquals(0, out.getRGB(c[0], c[1]) >>> 24, "transparent background at " + c[0] + "," + c[1]);
        }
        // Pixels moved with the pose: a vertex bound firmly to the raised hand shows the picture's
        // colour from its rest place at its posed place.
        RiggedCharacter ch = GuiDriver.get(() -> model().character());
        CanvasMesh mesh = ch.mesh();
        BufferedImage pic = ch.picture();
        int hand = bone("hand_r");
        int lower = bone("lower_arm_r");
        int best = -1;
        double bestMove = 0;
        for (int v = 0; v < mesh.vertexCount(); v++) {
            double rx = mesh.restPositions()[2 * v], ry = mesh.restPositions()[2 * v + 1];
            if (ch.weights().get(v, hand) + ch.weights().get(v, lower) < 0.95 || !opaqueAround(pic, (int) rx, (int) ry)) {
                continue;
            }
            double d = Math.hypot(ch.positions()[2 * v] - rx, ch.positions()[2 * v + 1] - ry);
            if (d > bestMove) {
                bestMove = d;
                best = v;
            }
        }
        assertTrue(best >= 0 && bestMove > 30, "a hand vertex moved far (" + bestMove + " px)");
        int rx = (int) mesh.restPositions()[2 * best], ry = (int) mesh.restPositions()[2 * best + 1];
        int px = (int) Math.floor(ch.positions()[2 * best]), py = (int) Math.floor(ch.positions()[2 * best + 1]);
        int expected = pic.getRGB(rx, ry);
        int actual = out.getRGB(px, py);
        assertEquals(255, actual >>> 24, "opaque where the hand went");
        assertTrue(maxChannelDiff(expected, actual) < 60, String.format("hand colour %08X moved to (%d,%d), found %08X", expected, px, py, actual));

        // The same, rendered independently, pixel for pixel; and with bones at twice the size.
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            r.setTriangleOrder(ch.triangleOrder());
            BufferedImage ref = r.render(mesh, ch.positions(), pic, new RenderStyle());
            int differing = 0, worst = 0;
            String first = "";
            for (int y = 0; y < 500; y++) {
                for (int x = 0; x < 400; x++) {
                    if (ref.getRGB(x, y) != out.getRGB(x, y)) {
                        if (differing++ == 0) {
                            first = String.format(" first at (%d,%d): %08X vs %08X", x, y, ref.getRGB(x, y), out.getRGB(x, y));
                        }
                        worst = Math.max(worst, maxChannelDiff(ref.getRGB(x, y), out.getRGB(x, y)));
                    }
                }
            }
            // Different contexts may round a premultiplied channel differently by one.
            assertTrue(worst <= 2, differing + " pixels differ from an independent render, worst by " + worst + first);
        }
        Path big = dir.resolve("posed-bones.png");
        gui.prompts.answer(new Prompts.PngRequest(big, new ExportOptions(2, true, false)));
        gui.perform("file.exportPng");
        BufferedImage b2 = PictureIO.read(big);
        assertEquals(800, b2.getWidth());
        assertEquals(1000, b2.getHeight());
        float[] seg = GuiDriver.get(() -> model().display().segments().clone());
        int spine = bone("spine");
        int mx = (int) Math.round((seg[4 * spine] + seg[4 * spine + 2])), my = (int) Math.round((seg[4 * spine + 1] + seg[4 * spine + 3]));
        int c = b2.getRGB(mx, my);
        int plain = out.getRGB(mx / 2, my / 2);
        assertTrue((c & 0xFF) > (plain & 0xFF) + 40,
                String.format("a blue bone drawn over the spine's middle: %08X there, %08X without bones", c, plain));
        gui.screenshot("08-exported");
    }

    @Test
    @Order(10)
    void exportAnimationWritesNumberedFrames() throws Exception {
        Path frames = dir.resolve("frames");
        gui.prompts.answer(new Prompts.AnimationRequest(frames, "walkin", 5, ExportCommands.CURRENT_POSE, "jump",
                new ExportOptions(1, false, false)));
        gui.perform("file.exportAnimation");
        gui.waitFor("the export finishes", () -> Files.exists(frames.resolve("walkin_0005.png"))
                || !gui.prompts.failures.isEmpty(), 30_000);
        gui.idle();
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        for (int k = 1; k <= 5; k++) {
            assertTrue(Files.exists(frames.resolve(String.format("walkin_%04d.png", k))), "frame " + k);
        }
        assertFalse(Files.exists(frames.resolve("walkin_0006.png")));
        BufferedImage first = PictureIO.read(frames.resolve("walkin_0001.png"));
        BufferedImage last = PictureIO.read(frames.resolve("walkin_0005.png"));
        BufferedImage current = PictureIO.read(dir.resolve("posed.png"));
        assertEquals(0, differing(first, current), "frame 1 is the current pose");
        assertTrue(differing(first, last) > 500, "the last frame is another pose");
    }

    @Test
    @Order(11)
    void projectSavesAndReopensAndAsksBeforeDiscarding() {
        Path project = dir.resolve("hero.posegen");
        gui.prompts.answer(project);
        gui.perform("file.saveAs");
        assertTrue(Files.exists(project));
        assertFalse(GuiDriver.get(() -> gui.window.getTitle()).endsWith("*"));
        assertTrue(GuiDriver.get(() -> gui.window.getTitle()).contains("hero.posegen"));
        double[] saved = GuiDriver.get(() -> model().pose().toArray());
        GuiDriver.on(() -> model().posing().rotateBone(0, 0.3, false));
        assertTrue(GuiDriver.get(() -> gui.window.getTitle()).endsWith("*"));
        gui.prompts.answer(Prompts.SaveChoice.CANCEL);
        gui.perform("file.open");
        assertEquals(0.3, GuiDriver.get(() -> model().pose().rotation(0)) - saved[0], 1e-9, "cancel keeps the changes");
        gui.prompts.answer(Prompts.SaveChoice.DISCARD).answer(project);
        gui.perform("file.open");
        gui.awaitBound();
        double[] r = GuiDriver.get(() -> model().pose().toArray());
        for (int b = 0; b < r.length; b++) {
            assertEquals(saved[b], r[b], 1e-4, "bone " + b);
        }
        assertFalse(GuiDriver.get(() -> model().isDirty()));
        assertTrue(gui.prompts.answers.isEmpty());
    }

    @Test
    @Order(12)
    void posesAndRigsAreSavedAndTheBipedCanBePlacedAgain() throws Exception {
        Path mine = dir.resolve("user-poses").resolve("mine.json");
        gui.prompts.answer(mine);
        gui.perform("pose.save");
        assertTrue(gui.prompts.failures.isEmpty(), gui.prompts.failures.toString());
        org.posegen.skeleton.Pose p = org.posegen.io.PoseIO.read(mine);
        assertEquals(angleDeg("upper_arm_r"), p.anglesDegrees().get("upper_arm_r"), 0.01);
        Component button = named("pose.mine");
        assertNotNull(button, "a button for the user's own pose");

        Path rig = dir.resolve("saved.rig.json");
        gui.prompts.answer(rig);
        gui.perform("file.saveRig");
        org.posegen.skeleton.SkeletonData back = org.posegen.io.RigIO.read(rig);
        assertEquals(GuiDriver.get(() -> model().rig().boneCount()), back.boneCount());
        assertEquals(GuiDriver.get(() -> model().rig().bone(5)), back.bone(5));

        gui.perform("skeleton.placeBiped");
        assertEquals("Undo Place biped over picture", GuiDriver.get(() -> model().undoName()));
        assertEquals(Mode.FIT, GuiDriver.get(() -> model().mode()));
        gui.perform("edit.undo");
        assertEquals(back.bone(5), GuiDriver.get(() -> model().rig().bone(5)));
    }

    @Test
    @Order(13)
    void badInputIsReportedAndChangesNothing() throws Exception {
        Path corrupt = dir.resolve("broken.png");
        Files.write(corrupt, new byte[]{(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10, 1, 2, 3});
        BufferedImage before = GuiDriver.get(() -> model().picture());
        gui.prompts.answer(corrupt);
        gui.perform("file.import");
        assertEquals(1, gui.prompts.failures.size());
        String f = gui.prompts.failures.get(0);
        assertTrue(f.startsWith("Import Picture: ") && f.contains("broken.png") && f.contains("corrupt"), f);
        assertSame(before, GuiDriver.get(() -> model().picture()));
        Path badProject = dir.resolve("bad.posegen");
        Files.writeString(badProject, "{\"posegen\": 1, \"picture\": \"biped.png\"}");
        gui.prompts.answer(badProject);
        gui.perform("file.open");
        assertTrue(gui.prompts.failures.get(1).contains("bad.posegen: missing field \"rig\""), gui.prompts.failures.get(1));
        gui.prompts.failures.clear();
    }

    @Test
    @Order(14)
    void droppingAPictureImportsIt() throws Exception {
        Path other = dir.resolve("dropped.png");
        BufferedImage img = TestRigs.pictureOf(TestRigs.biped(), 300, 450);
        ImageIO.write(img, "png", other.toFile());
        Transferable t = new Transferable() {
            @Override
            public DataFlavor[] getTransferDataFlavors() {
                return new DataFlavor[]{DataFlavor.javaFileListFlavor};
            }

            @Override
            public boolean isDataFlavorSupported(DataFlavor flavor) {
                return DataFlavor.javaFileListFlavor.equals(flavor);
            }

            @Override
            public Object getTransferData(DataFlavor flavor) {
                return List.of(new File(other.toString()));
            }
        };
        boolean accepted = GuiDriver.get(() -> {
            JComponent target = gui.window.view().component();
            return target.getTransferHandler().importData(new TransferHandler.TransferSupport(target, t));
        });
        assertTrue(accepted);
        gui.waitFor("the dropped picture is imported", () -> model().picture().getWidth() == 300, 5_000);
        assertEquals("Undo Import picture dropped.png", GuiDriver.get(() -> model().undoName()));
        gui.screenshot("09-dropped-picture");
    }

    @Test
    @Order(15)
    void quittingWithUnsavedChangesAsksFirst() {
        gui.prompts.answer(Prompts.SaveChoice.CANCEL);
        gui.perform("file.quit");
        assertTrue(GuiDriver.get(() -> gui.window.isDisplayable()), "cancel keeps the window open");
        gui.prompts.answer(Prompts.SaveChoice.DISCARD);
        gui.perform("file.quit");
        assertFalse(GuiDriver.get(() -> gui.window.isDisplayable()), "closed after discarding");
        assertTrue(gui.prompts.answers.isEmpty());
    }

    private static boolean opaqueAround(BufferedImage p, int x, int y) {
        for (int dy = -3; dy <= 3; dy++) {
            for (int dx = -3; dx <= 3; dx++) {
                int xx = x + dx, yy = y + dy;
                if (xx < 0 || yy < 0 || xx >= p.getWidth() || yy >= p.getHeight() || (p.getRGB(xx, yy) >>> 24) != 255) {
                    return false;
                }
            }
        }
        return true;
    }

    private static int maxChannelDiff(int a, int b) {
        int m = 0;
        for (int s = 0; s < 32; s += 8) {
            m = Math.max(m, Math.abs(((a >> s) & 0xFF) - ((b >> s) & 0xFF)));
        }
        return m;
    }

    private static int differing(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) {
                    n++;
                }
            }
        }
        return n;
    }
}
