package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.imageio.ImageIO;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;

import com.fasterxml.jackson.databind.JsonNode;
import de.javagl.jgltf.model.AnimationModel;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshPrimitiveModel;
import de.javagl.jgltf.model.NodeModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.export.ExportFormat;
import org.posegen.io.Json;
import org.posegen.skeleton.SkeletonData;

/**
 * File ▸ Export for Engines through the window: the real dialog (screenshot), then a .glb and a
 * Spine JSON exported with scripted answers, read back (JglTF for the glb, Jackson for Spine) and
 * checked against the editor's rig, mesh and the clips chosen; a second export over the first asks
 * before replacing the set.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class EngineExportGuiTest extends ScriptedWindowGuiTest {
    @TempDir
    static Path dir;

    private JDialog waitForDialog(String title) {
        return gui.waitForDialog(title);
    }

    @Test
    @Order(1)
    void theDialogOffersTheFormatsClipsFileAndInfluences() {
        Path start = dir.resolve("shown.gltf");
        SwingPrompts real = GuiDriver.get(() -> new SwingPrompts(gui.window, dir));
        SwingUtilities.invokeLater(() -> real.exportForEngines(new Prompts.EngineRequest(ExportFormat.GLTF, List.of("walk"),
                start, 4), List.of("jump", "walk", "wave")));
        JDialog d = waitForDialog("Export for engines");
        JLabel files = (JLabel) GuiDriver.get(() -> EditorWindow.findByName(d.getContentPane(), "engines.files"));
        assertTrue(GuiDriver.get(files::getText).contains("shown.gltf, shown.bin") || GuiDriver.get(files::getText)
                .contains("shown.png, shown.bin, shown.gltf"), GuiDriver.get(files::getText));
        assertNotNull(GuiDriver.get(() -> EditorWindow.findByName(d.getContentPane(), "engines.clip.wave")));
        gui.screenshot("40-export-for-engines-dialog");
        @SuppressWarnings("unchecked")
        JComboBox<ExportFormat> format = (JComboBox<ExportFormat>) GuiDriver.get(() ->
                EditorWindow.findByName(d.getContentPane(), "engines.format"));
        GuiDriver.on(() -> format.setSelectedItem(ExportFormat.DRAGONBONES));
        String text = GuiDriver.get(files::getText);
        assertTrue(text.contains("shown_tex.png, shown_tex.json, shown_ske.json"), "the file follows the format: " + text);
        gui.screenshot("41-export-for-engines-dragonbones");
        gui.key(java.awt.event.KeyEvent.VK_ESCAPE);
        gui.waitFor("the dialog closes", () -> !d.isShowing(), 5_000);
    }

    /** Runs the action later (its progress dialog is modal) and waits until the main file is there. */
    private void export(Prompts.EngineRequest r, Path main) {
        gui.prompts.answer(r);
        SwingUtilities.invokeLater(() -> gui.window.action("file.exportEngines").perform());
        gui.waitFor(main.getFileName() + " is written", () -> Files.exists(main) || !gui.prompts.failures.isEmpty(), 60_000);
        gui.waitFor("the export is done", () -> gui.window.statusBar().hintText().contains(main.getFileName() + " with")
                || !gui.prompts.failures.isEmpty(), 30_000);
        gui.idle();
        assertEquals(List.of(), gui.prompts.failures);
    }

    @Test
    @Order(2)
    void exportsAGlbWithTheChosenClips() throws Exception {
        Path glb = dir.resolve("hero.glb");
        export(new Prompts.EngineRequest(ExportFormat.GLB, List.of("walk", "wave"), glb, 4), glb);
        assertTrue(gui.prompts.engineClips.containsAll(List.of("jump", "walk", "wave")), "the shipped clips are offered: "
                + gui.prompts.engineClips);
        GltfModel g = new GltfModelReader().read(glb.toUri());
        SkeletonData rig = GuiDriver.get(() -> gui.model().rig());
        List<String> joints = new ArrayList<>();
        for (NodeModel n : g.getSkinModels().get(0).getJoints()) {
            joints.add(n.getName());
        }
        List<String> bones = new ArrayList<>();
        for (int b = 0; b < rig.boneCount(); b++) {
            bones.add(rig.bone(b).name());
        }
        assertEquals(bones, joints, "the skin's joints are the rig's bones in order");
        List<String> animations = g.getAnimationModels().stream().map(AnimationModel::getName).toList();
        assertEquals(List.of("walk", "wave"), animations);
        MeshPrimitiveModel prim = g.getMeshModels().get(0).getMeshPrimitiveModels().get(0);
        int vertices = GuiDriver.get(() -> gui.model().mesh().vertexCount());
        assertEquals(vertices, prim.getAttributes().get("POSITION").getCount(), "the editor's canvas");
        assertEquals(4, prim.getAttributes().get("JOINTS_0").getElementType().getNumComponents());
        assertTrue(!prim.getAttributes().containsKey("JOINTS_1"), "4 influences: one set");
        assertTrue(GuiDriver.get(() -> gui.window.statusBar().hintText()).contains("hero.glb with 2 clips"));
    }

    @Test
    @Order(3)
    void exportsSpineJsonAndAsksBeforeReplacingTheSet() throws Exception {
        int head = GuiDriver.get(() -> gui.model().rig().indexOf("head"));
        GuiDriver.on(() -> gui.model().posing().rotateBone(head, Math.toRadians(25), false));
        Path json = dir.resolve("spine/hero.json");
        Files.createDirectories(json.getParent());
        export(new Prompts.EngineRequest(ExportFormat.SPINE, List.of("jump"), json, 2), json);
        JsonNode root = Json.read(json);
        assertTrue(root.get("skeleton").get("spine").asText().startsWith("4.2"));
        SkeletonData rig = GuiDriver.get(() -> gui.model().rig());
        assertEquals(rig.boneCount(), root.get("bones").size());
        assertEquals(List.of("jump"), iterable(root.get("animations").fieldNames()));
        BufferedImage tex = ImageIO.read(json.resolveSibling("hero.png").toFile());
        BufferedImage pic = GuiDriver.get(() -> gui.model().picture());
        assertEquals(pic.getWidth() + "x" + pic.getHeight(), tex.getWidth() + "x" + tex.getHeight());
        assertTrue(Files.readString(json.resolveSibling("hero.atlas")).startsWith("hero.png\n"));
        JsonNode mesh = root.get("skins").get(0).get("attachments").elements().next().elements().next();
        assertEquals("mesh", mesh.get("type").asText());

        // again with no clip: the set exists, so the editor asks first; declined, nothing changes
        byte[] before = Files.readAllBytes(json);
        gui.prompts.answer(new Prompts.EngineRequest(ExportFormat.SPINE, List.of(), json, 2)).answer(false);
        gui.perform("file.exportEngines");
        assertEquals(List.of(), gui.prompts.failures);
        assertTrue(java.util.Arrays.equals(before, Files.readAllBytes(json)), "declined: the old file stays");
        assertTrue(gui.prompts.answers.isEmpty(), "asked before replacing");
    }

    private static List<String> iterable(java.util.Iterator<String> it) {
        List<String> r = new ArrayList<>();
        it.forEachRemaining(r::add);
        return r;
    }
}
