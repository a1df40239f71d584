package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Window;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;

import javax.swing.JDialog;

import com.formdev.flatlaf.FlatDarkLaf;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.editor.document.Mode;
import org.posegen.io.Home;
import org.posegen.io.PoseIO;
import org.posegen.io.ProjectIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/**
 * {@code ./posegen FILE} with a bad file, as a file manager starts it: the window opens on the
 * default character and a dialog names the file and the problem; a project whose picture was moved
 * offers to locate it and keeps the rest of the project (rig, settings, pose), or, declined, leaves
 * the default character.
 */
class StartupFileGuiTest {
    @TempDir
    Path dir;
    final ScriptedPrompts prompts = new ScriptedPrompts();

    @BeforeEach
    void display() {
        GuiDriver.requireDisplay();
    }

    /** Starts as the launcher does (window shown, then what it does once shown), runs {@code check}, closes. */
    private void start(Path file, java.util.function.Consumer<EditorWindow> check) {
        AtomicReference<EditorWindow> w = new AtomicReference<>();
        AtomicReference<Runnable> after = new AtomicReference<>();
        GuiDriver.on(() -> {
            FlatDarkLaf.setup();
            EditorApp.Started s = EditorApp.open(EditorApp.Options.interactive(file));
            s.window().setPrompts(prompts);
            s.window().setSize(1200, 800);
            s.window().setVisible(true);
            w.set(s.window());
            after.set(s.afterShown());
        });
        try {
            if (after.get() != null) {
                GuiDriver.on(after.get());
            }
            GuiDriver.on(() -> check.accept(w.get()));
        } finally {
            GuiDriver.on(() -> {
                w.get().model().replaceDocument(w.get().model().document().state(), w.get().model().mode(), null);
                w.get().dispose();
            });
        }
    }

    private static void assertDefaultCharacter(EditorWindow w) {
        assertEquals(Home.defaultPicture().toAbsolutePath(), w.model().document().picturePath());
        assertNull(w.model().projectFile());
        assertFalse(w.model().isDirty());
    }

    @Test
    void aCorruptPictureOpensTheDefaultCharacterAndNamesTheFile() throws Exception {
        Path bad = Files.write(dir.resolve("corrupt.png"), new byte[]{(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10, 1, 2, 3});
        start(bad, w -> {
            assertDefaultCharacter(w);
            assertEquals(1, prompts.failures.size(), prompts.failures.toString());
            String f = prompts.failures.get(0);
            assertTrue(f.startsWith("Open corrupt.png: " + bad) && f.contains("corrupt or truncated"), f);
        });
    }

    @Test
    void aMissingOrBrokenProjectOpensTheDefaultCharacterAndNamesTheFile() throws Exception {
        Path missing = dir.resolve("nowhere.posegen");
        start(missing, w -> {
            assertDefaultCharacter(w);
            assertEquals(1, prompts.failures.size());
            assertTrue(prompts.failures.get(0).contains(missing.toString()), prompts.failures.get(0));
        });
        prompts.failures.clear();
        Path broken = Files.writeString(dir.resolve("broken.posegen"), "{\"posegen\": 1, \"picture\": 3}");
        start(broken, w -> {
            assertDefaultCharacter(w);
            assertEquals(1, prompts.failures.size());
            assertTrue(prompts.failures.get(0).contains(broken + ": \"picture\""), prompts.failures.get(0));
        });
    }

    /** A project of the default character in the wave pose with rigid blending, whose picture is then moved away. */
    private Path projectWithMovedPicture(Path movedTo) throws Exception {
        Path pics = Files.createDirectories(dir.resolve("pictures"));
        Path pic = Files.copy(Home.defaultPicture(), pics.resolve("hero.png"));
        SkeletonData rig = RigIO.read(Home.defaultRig());
        Pose wave = PoseIO.read(PoseIO.locate("wave", Home.poseFolders()));
        BindSettings rigid = new BindSettings(SkinningMethod.CONTOUR, 30, 6, true, BlendMode.RIGID);
        Path project = Files.createDirectories(dir.resolve("projects")).resolve("hero.posegen");
        ProjectIO.write(project, new ProjectIO.Project(pic, rig, rigid, wave));
        Files.createDirectories(movedTo.getParent());
        Files.move(pic, movedTo);
        return project;
    }

    @Test
    void aProjectWhosePictureMovedOffersToLocateItAndKeepsTheRest() throws Exception {
        Path moved = dir.resolve("elsewhere/hero.png");
        Path project = projectWithMovedPicture(moved);
        Path notAPicture = Files.writeString(dir.resolve("elsewhere/notes.png"), "text");
        prompts.answer(true).answer(notAPicture) // the first file chosen is no picture: asked again
                .answer(true).answer(moved);
        start(project, w -> {
            assertEquals(List.of(), prompts.failures, "asked, not failed");
            assertEquals(List.of(project.getParent(), project.getParent()), prompts.offered,
                    "the file dialog starts in the project's folder");
            assertEquals(moved.toAbsolutePath(), w.model().document().picturePath());
            assertEquals(project.toAbsolutePath(), w.model().projectFile());
            assertEquals(Mode.POSE, w.model().mode());
            assertEquals(RigIO.toJson(RigIO.read(Home.defaultRig())), RigIO.toJson(w.model().rig()), "the rig is kept");
            assertEquals(new BindSettings(SkinningMethod.CONTOUR, 30, 6, true, BlendMode.RIGID), w.model().settings(),
                    "the skinning settings are kept");
            LocalPose wave = PoseIO.localPose(project, w.model().rig(), PoseIO.read(PoseIO.locate("wave", Home.poseFolders())));
            for (int b = 0; b < wave.boneCount(); b++) {
                assertEquals(wave.rotation(b), w.model().pose().rotation(b), 1e-12, "the pose is kept");
            }
            assertTrue(w.model().isDirty(), "the project still names the old place: saving is due");
            assertTrue(w.getTitle().endsWith(" *"), w.getTitle());
            String hint = w.statusBar().hintText();
            assertTrue(hint.contains("with the picture hero.png; save the project to keep it"), hint);
        });
        // saved, the project names the new place and opens without a question
        assertTrue(prompts.answers.isEmpty());
    }

    @Test
    void declinedTheDefaultCharacterStays() throws Exception {
        Path project = projectWithMovedPicture(dir.resolve("gone/hero.png"));
        prompts.answer(false);
        start(project, w -> {
            assertDefaultCharacter(w);
            assertEquals(List.of(), prompts.failures);
            assertTrue(w.statusBar().hintText().startsWith("Did not open hero.posegen: its picture hero.png cannot be read"),
                    w.statusBar().hintText());
        });
        assertTrue(prompts.answers.isEmpty(), "one question");
    }

    @Test
    void theQuestionNamesTheProjectAndThePicture() throws Exception {
        Path project = projectWithMovedPicture(dir.resolve("gone/hero.png"));
        AtomicReference<EditorWindow> w = new AtomicReference<>();
        AtomicReference<Runnable> after = new AtomicReference<>();
        GuiDriver.on(() -> {
            FlatDarkLaf.setup();
            EditorApp.Started s = EditorApp.open(EditorApp.Options.interactive(project));
            s.window().setSize(1200, 800);
            s.window().setVisible(true);
            w.set(s.window());
            after.set(s.afterShown());
        });
        try {
            javax.swing.SwingUtilities.invokeLater(after.get()); // the real dialog, as the launcher shows it
            JDialog q = null;
            long end = System.currentTimeMillis() + 10_000;
            while (q == null && System.currentTimeMillis() < end) {
                for (Window win : Window.getWindows()) {
                    if (win instanceof JDialog jd && jd.isShowing() && "Picture not found".equals(jd.getTitle())) {
                        q = jd;
                    }
                }
                GuiDriver.sleep(50);
            }
            assertTrue(q != null, "the question shows");
            GuiDriver.sleep(400);
            java.awt.Rectangle r = GuiDriver.get(() -> w.get().getBounds());
            try {
                java.awt.image.BufferedImage img = new java.awt.Robot().createScreenCapture(r);
                Path shots = Path.of(System.getProperty("posegen.screenshots",
                        System.getProperty("java.io.tmpdir") + "/posegen-editor-screenshots"));
                Files.createDirectories(shots);
                javax.imageio.ImageIO.write(img, "png", shots.resolve("42-locate-the-picture.png").toFile());
            } catch (java.awt.AWTException e) {
                throw new IllegalStateException(e);
            }
            JDialog shown = q;
            String text = GuiDriver.get(() -> texts(shown.getContentPane()));
            assertTrue(text.contains(project.toString()) && text.contains("hero.png") && text.contains("Locate the picture?"), text);
            GuiDriver.on(shown::dispose); // "No"
        } finally {
            GuiDriver.on(() -> w.get().dispose());
        }
    }

    private static String texts(java.awt.Component c) {
        StringBuilder b = new StringBuilder();
        if (c instanceof javax.swing.JLabel l) {
            b.append(l.getText()).append('\n');
        }
        if (c instanceof javax.swing.text.JTextComponent t) {
            b.append(t.getText()).append('\n');
        }
        if (c instanceof java.awt.Container ct) {
            for (java.awt.Component ch : ct.getComponents()) {
                b.append(texts(ch));
            }
        }
        return b.toString();
    }
}
