package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.zip.CRC32;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.editor.ExportOptions;
import org.posegen.editor.document.Mode;
import org.posegen.io.Home;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.Unwritable;

/**
 * Every kind of bad file the command line refuses, opened through the editor's dialogs (Import
 * Picture, Open Project, Load Rig, a stored pose, the exports) and dropped onto the window: each
 * gives one dialog naming the file and the problem, and the open document is exactly as it was
 * (picture, rig, pose, history, project). The files are made by the test.
 */
class BadFilesGuiTest extends ScriptedWindowGuiTest {
    @TempDir
    static Path dir;

    /** What must not change. */
    private record State(BufferedImage picture, Path picturePath, SkeletonData rig, double[] pose, String undo, boolean dirty,
                         Path project, Mode mode) {
    }

    private State state() {
        return GuiDriver.get(() -> {
            var m = gui.model();
            double[] pose = new double[m.rig().boneCount()];
            for (int b = 0; b < pose.length; b++) {
                pose[b] = m.pose().rotation(b);
            }
            return new State(m.picture(), m.document().picturePath(), m.rig(), pose, m.undoName(), m.isDirty(),
                    m.projectFile(), m.mode());
        });
    }

    private void assertUntouched(State before, String what) {
        State now = state();
        assertSame(before.picture(), now.picture(), what + ": the picture");
        assertEquals(before.picturePath(), now.picturePath(), what + ": the picture's file");
        assertEquals(before.rig(), now.rig(), what + ": the rig");
        assertArrayEquals(before.pose(), now.pose(), what + ": the pose");
        assertEquals(before.undo(), now.undo(), what + ": the history");
        assertEquals(before.dirty(), now.dirty(), what + ": unsaved changes");
        assertEquals(before.project(), now.project(), what + ": the project file");
        assertEquals(before.mode(), now.mode(), what + ": the mode");
    }

    /** One dialog, naming the file. */
    private void assertOneDialogNaming(Path file, String what) {
        List<String> f = gui.prompts.failures;
        assertEquals(1, f.size(), what + ": one dialog, got " + f);
        assertTrue(f.get(0).contains(file.getFileName().toString()), what + ": the dialog names the file: " + f.get(0));
        assertTrue(!f.get(0).contains("Exception") && !f.get(0).contains("\tat "), what + ": no trace: " + f.get(0));
        gui.prompts.failures.clear();
    }

    // ------------------------------------------------------------------ the bad files

    private static byte[] png(int w, int h) throws IOException {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        img.setRGB(w / 2, h / 2, 0xff336699);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }

    /** A valid PNG whose header claims {@code w} x {@code h} pixels (with a correct checksum). */
    private static byte[] claimedSize(int w, int h) throws IOException {
        byte[] b = png(8, 8);
        ByteBuffer.wrap(b, 16, 8).putInt(w).putInt(h);
        CRC32 crc = new CRC32();
        crc.update(b, 12, 17); // "IHDR" and its 13 bytes
        ByteBuffer.wrap(b, 29, 4).putInt((int) crc.getValue());
        return b;
    }

    private static Path write(String name, byte[] content) throws IOException {
        return Files.write(dir.resolve(name), content);
    }

    private static Path write(String name, String content) throws IOException {
        return write(name, content.getBytes(StandardCharsets.UTF_8));
    }

    private static Path fifo(String name) throws Exception {
        Path p = dir.resolve(name);
        assertEquals(0, new ProcessBuilder("mkfifo", p.toString()).start().waitFor(), "mkfifo");
        return p;
    }

    private static Map<String, Path> badPictures() throws Exception {
        Map<String, Path> m = new LinkedHashMap<>();
        byte[] good = png(60, 40);
        byte[] corrupt = good.clone();
        for (int i = 40; i < corrupt.length - 12; i++) {
            corrupt[i] ^= 0x5a;
        }
        m.put("corrupt PNG", write("corrupt.png", corrupt));
        m.put("truncated PNG", write("truncated.png", java.util.Arrays.copyOf(good, good.length / 2)));
        m.put("huge PNG", write("huge.png", claimedSize(40000, 40000)));
        m.put("empty file", write("empty.png", new byte[0]));
        m.put("text named .png", write("text.png", "not a picture"));
        m.put("fully transparent", write("clear.png", transparent()));
        m.put("FIFO", fifo("pipe.png"));
        m.put("folder", Files.createDirectories(dir.resolve("folder.png")));
        m.put("missing", dir.resolve("missing.png"));
        return m;
    }

    private static byte[] transparent() throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(new BufferedImage(30, 30, BufferedImage.TYPE_INT_ARGB), "png", out);
        return out.toByteArray();
    }

    private static String rigJson(String bones) {
        return "{\"name\": \"bad\", \"bones\": [" + bones + "]}";
    }

    private static Map<String, Path> badRigs() throws Exception {
        Map<String, Path> m = new LinkedHashMap<>();
        m.put("malformed rig", write("malformed.rig.json", "{\"name\": \"x\", \"bones\": [{"));
        m.put("rig not an object", write("array.rig.json", "[1, 2, 3]"));
        m.put("rig without bones", write("none.rig.json", rigJson("")));
        m.put("unknown parent", write("orphan.rig.json", rigJson(
                "{\"name\": \"a\", \"parent\": \"ghost\", \"start\": [0, 0], \"end\": [10, 0]}")));
        m.put("duplicate names", write("twice.rig.json", rigJson(
                "{\"name\": \"a\", \"parent\": null, \"start\": [0, 0], \"end\": [10, 0]},"
                        + "{\"name\": \"a\", \"parent\": \"a\", \"start\": [10, 0], \"end\": [20, 0]}")));
        m.put("parent cycle", write("cycle.rig.json", rigJson(
                "{\"name\": \"a\", \"parent\": \"b\", \"start\": [0, 0], \"end\": [10, 0]},"
                        + "{\"name\": \"b\", \"parent\": \"a\", \"start\": [10, 0], \"end\": [20, 0]}")));
        m.put("huge coordinate", write("far.rig.json", rigJson(
                "{\"name\": \"a\", \"parent\": null, \"start\": [0, 0], \"end\": [1e308, 0]}")));
        m.put("zero-length bone", write("dot.rig.json", rigJson(
                "{\"name\": \"a\", \"parent\": null, \"start\": [5, 5], \"end\": [5, 5]}")));
        m.put("rig FIFO", fifo("pipe.rig.json"));
        m.put("rig folder", Files.createDirectories(dir.resolve("folder.rig.json")));
        return m;
    }

    private static Map<String, Path> badProjects(Path goodPicture) throws Exception {
        String rig = Files.readString(Home.defaultRig());
        String pic = goodPicture.toString().replace("\\", "/");
        java.util.function.Function<String, String> project = extra -> "{\"posegen\": 1, \"picture\": \"" + pic + "\", \"rig\": "
                + rig + ", \"skinning\": {\"method\": \"gaussian\", \"sigma\": null}, \"pose\": {\"name\": \"p\", \"angles\": {}}"
                + extra + "}";
        Map<String, Path> m = new LinkedHashMap<>();
        m.put("malformed project", write("malformed.posegen", "{\"posegen\": 1, \"picture\": "));
        m.put("wrong version", write("v9.posegen", project.apply("").replace("\"posegen\": 1", "\"posegen\": 9")));
        m.put("sigma out of range", write("sigma.posegen", project.apply("").replace("\"sigma\": null", "\"sigma\": 1e-300")));
        m.put("pose naming an unknown bone", write("ghost.posegen",
                project.apply("").replace("\"angles\": {}", "\"angles\": {\"ghost\": 10}")));
        m.put("pose angle out of range", write("spin.posegen",
                project.apply("").replace("\"angles\": {}", "\"angles\": {\"head\": 1e308}")));
        m.put("weights not a map", write("weights.posegen", project.apply(", \"weights\": 5")));
        m.put("unknown field", write("extra.posegen", project.apply(", \"surprise\": true")));
        m.put("picture is a FIFO", write("fifo-picture.posegen", project.apply("").replace(pic, fifo("pic-pipe.png").toString())));
        m.put("picture corrupt", write("corrupt-picture.posegen", project.apply("").replace(pic,
                dir.resolve("corrupt.png").toString())));
        m.put("project FIFO", fifo("pipe.posegen"));
        m.put("project folder", Files.createDirectories(dir.resolve("folder.posegen")));
        return m;
    }

    private static Map<String, Path> badPoses() throws Exception {
        Map<String, Path> m = new LinkedHashMap<>();
        m.put("malformed pose", write("zz-malformed.json", "{\"name\": \"x\", \"angles\": {"));
        m.put("pose not an object", write("zz-array.json", "[]"));
        m.put("pose of only unknown bones", write("zz-ghost.json", "{\"name\": \"ghost\", \"angles\": {\"ghost\": 10}}"));
        m.put("pose angle NaN", write("zz-nan.json", "{\"name\": \"nan\", \"angles\": {\"head\": NaN}}"));
        m.put("pose angle huge", write("zz-huge.json", "{\"name\": \"huge\", \"angles\": {\"head\": 1e308}}"));
        return m;
    }

    // ------------------------------------------------------------------ the tests

    @Test
    void importPictureAndDroppingOneRefuseBadPicturesAndKeepTheDocument() throws Exception {
        State before = state();
        for (Map.Entry<String, Path> e : badPictures().entrySet()) {
            gui.prompts.answer(e.getValue());
            gui.perform("file.import");
            assertOneDialogNaming(e.getValue(), "Import Picture, " + e.getKey());
            assertUntouched(before, "Import Picture, " + e.getKey());
            GuiDriver.on(() -> gui.window.dropped(e.getValue()));
            gui.idle();
            assertOneDialogNaming(e.getValue(), "dropped " + e.getKey());
            assertUntouched(before, "dropped " + e.getKey());
        }
        Path other = write("notes.txt", "hello");
        GuiDriver.on(() -> gui.window.dropped(other));
        gui.idle();
        assertOneDialogNaming(other, "a dropped text file");
        assertUntouched(before, "a dropped text file");
    }

    @Test
    void aProjectWhosePaintedWeightsAreDamagedOpensWithANoticeInsteadOfARefusal() throws Exception {
        Path good = write("good.png", Files.readAllBytes(Home.defaultPicture()));
        String rig = Files.readString(Home.defaultRig());
        Path f = write("weights2.posegen", "{\"posegen\": 1, \"picture\": \"" + good.toString().replace("\\", "/") + "\", \"rig\": "
                + rig + ", \"skinning\": {\"method\": \"contour\", \"sigma\": null}, \"pose\": {\"name\": \"p\", \"angles\": {}},"
                + " \"weights\": {\"encoding\": \"sparse-f32-deflate-base64\", \"data\": \"!!!\"}}");
        byte[] bytes = Files.readAllBytes(f);
        gui.prompts.answer(f);
        gui.perform("file.open");
        assertTrue(gui.prompts.failures.isEmpty(), "no refusal: " + gui.prompts.failures);
        assertEquals(f, GuiDriver.get(() -> gui.model().projectFile()), "the project is open");
        gui.waitFor("the notice names the weights and the file", () -> {
            String hint = gui.window.statusBar().hintText();
            return hint.contains("painted weights of weights2.posegen") && hint.contains("computed afresh");
        }, 5_000);
        assertArrayEquals(bytes, Files.readAllBytes(f), "the file is untouched");
    }

    @Test
    void openProjectAndDroppingOneRefuseBadProjectsAndKeepTheDocument() throws Exception {
        Path good = write("good.png", Files.readAllBytes(Home.defaultPicture()));
        State before = state();
        for (Map.Entry<String, Path> e : badProjects(good).entrySet()) {
            boolean pictureProblem = e.getKey().startsWith("picture");
            for (boolean drop : new boolean[]{false, true}) {
                String what = (drop ? "dropped " : "Open Project, ") + e.getKey();
                if (before.dirty()) {
                    gui.prompts.answer(Prompts.SaveChoice.DISCARD); // the question about unsaved changes
                }
                if (!drop) {
                    gui.prompts.answer(e.getValue());
                }
                if (pictureProblem) {
                    gui.prompts.answer(false); // declines to locate the picture
                }
                if (drop) {
                    GuiDriver.on(() -> gui.window.dropped(e.getValue()));
                    gui.idle();
                } else {
                    gui.perform("file.open");
                }
                if (pictureProblem) {
                    assertTrue(gui.prompts.failures.isEmpty(), what + ": asked to locate the picture instead");
                    assertTrue(GuiDriver.get(() -> gui.window.statusBar().hintText()).contains("cannot be read"), what);
                } else {
                    assertOneDialogNaming(e.getValue(), what);
                }
                assertTrue(gui.prompts.answers.isEmpty(), what + ": every question asked");
                assertUntouched(before, what);
            }
        }
    }

    @Test
    void loadRigRefusesBadRigsAndKeepsTheDocument() throws Exception {
        State before = state();
        for (Map.Entry<String, Path> e : badRigs().entrySet()) {
            gui.prompts.answer(e.getValue());
            gui.perform("file.loadRig");
            assertOneDialogNaming(e.getValue(), "Load Rig, " + e.getKey());
            assertUntouched(before, "Load Rig, " + e.getKey());
        }
    }

    @Test
    void aBadStoredPoseIsRefusedAndKeepsTheDocument() throws Exception {
        Map<String, Path> poses = badPoses();
        fifo("zz-pipe.json");
        String old = System.getProperty("posegen.userPoses");
        System.setProperty("posegen.userPoses", dir.toString());
        try {
            GuiDriver.on(() -> gui.window.commands().pose().refreshLibrary());
            assertTrue(GuiDriver.get(() -> gui.window.actions().keySet().stream().noneMatch(k -> k.contains("zz-pipe"))),
                    "a FIFO among the poses is not offered (it would block when read)");
            State before = state();
            for (Map.Entry<String, Path> e : poses.entrySet()) {
                String id = ActionTable.STORED_POSES + "." + e.getValue().getFileName().toString().replaceFirst("\\.json$", "")
                        + ".user";
                assertTrue(GuiDriver.get(() -> gui.window.actions().containsKey(id)), "the pose is offered: " + id
                        + " in " + GuiDriver.get(() -> gui.window.actions().keySet()));
                gui.perform(id);
                assertOneDialogNaming(e.getValue(), "stored pose, " + e.getKey());
                assertUntouched(before, "stored pose, " + e.getKey());
            }
        } finally {
            if (old == null) {
                System.clearProperty("posegen.userPoses");
            } else {
                System.setProperty("posegen.userPoses", old);
            }
            GuiDriver.on(() -> gui.window.commands().pose().refreshLibrary());
        }
    }

    @Test
    void exportsIntoAnUnwritableFolderAreRefusedAndKeepTheDocument() throws Exception {
        Path ro = Unwritable.folder(dir);
        try {
            State before = state();
            Path png = ro.resolve("posed.png");
            gui.prompts.answer(new Prompts.PngRequest(png, new ExportOptions(1, false, false)));
            gui.perform("file.exportPng");
            assertOneDialogNaming(png, "Export PNG");
            Path glb = ro.resolve("hero.glb");
            gui.prompts.answer(new Prompts.EngineRequest(org.posegen.export.ExportFormat.GLB, List.of(), glb, 4));
            gui.perform("file.exportEngines");
            assertOneDialogNaming(glb, "Export for Engines");
            Path rig = ro.resolve("hero.rig.json");
            gui.prompts.answer(rig);
            gui.perform("file.saveRig");
            assertOneDialogNaming(rig, "Save Rig");
            Path project = ro.resolve("hero.posegen");
            gui.prompts.answer(project);
            gui.perform("file.saveAs");
            assertOneDialogNaming(project, "Save Project As");
            assertUntouched(before, "exports into " + ro);
        } finally {
            Unwritable.restore(ro);
        }
    }
}
