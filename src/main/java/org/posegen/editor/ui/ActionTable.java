package org.posegen.editor.ui;

import java.awt.event.KeyEvent;
import java.util.List;

import javax.swing.SpinnerNumberModel;

import org.posegen.editor.tools.Tool;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

import static org.posegen.editor.ui.ActionSpec.SEPARATOR;
import static org.posegen.editor.ui.ActionSpec.of;

/**
 * Every command of the editor as data: one row per action (id, menu text, key, icon, tooltip,
 * handler), in menu order. The menu bar ({@link MenuBarBuilder}), the key bindings, the toolbars
 * (by id) and Help ▸ Quick Start ({@link QuickStart}) are all made from this one table, so a new
 * command is one row and the help can never drift from the keys. Runs on the event thread.
 */
final class ActionTable {
    /** One menu of the menu bar: title, mnemonic and its rows. */
    record MenuSpec(String title, int mnemonic, List<ActionSpec> rows) {
    }

    /** The Pose menu's place for the stored poses. */
    static final String STORED_POSES = "pose.stored";

    private ActionTable() {
    }

    /**
     * The table.
     *
     * @param c          the commands
     * @param skin       the toolbar's skinning controls (the menu's method and blend items drive them)
     * @param actions    the actions made from the table (toggles read their own state there)
     * @param step       the rotate tools' step in degrees
     * @param focusAngle moves the keyboard focus into the bone panel's angle field
     */
    static List<MenuSpec> menus(Commands c, SkinningControls skin, ActionRegistry actions, SpinnerNumberModel step,
                                Runnable focusAngle) {
        SceneView view = c.view();
        FileCommands f = c.file();
        SkeletonCommands k = c.skeleton();
        PoseCommands p = c.pose();
        TimelineCommands tl = c.timeline();
        return List.of(
                new MenuSpec("File", KeyEvent.VK_F, List.of(
                        of("file.open", "Open Project…", "ctrl O", Icons.Kind.OPEN, "Open a project", f::openProject),
                        of("file.save", "Save Project", "ctrl S", Icons.Kind.SAVE, "Save the project", f::saveProject),
                        of("file.saveAs", "Save Project As…", "ctrl shift S", null, null, f::saveProjectAs),
                        SEPARATOR,
                        of("file.import", "Import Picture…", "ctrl I", Icons.Kind.IMPORT,
                                "Import a picture (PNG or JPEG); the skeleton is fitted to it", f::importPicture),
                        of("file.removeBackground", "Remove Background…", "ctrl alt B", null,
                                "Make a flat background transparent (a picture without transparency, such as a JPEG)",
                                f::removeBackground),
                        of("file.newClip", "New Clip", "ctrl alt N", null, "Start a new clip on the timeline", tl::newClip),
                        of("file.openClip", "Open Clip…", "ctrl alt O", null, "Open a clip file onto the timeline", tl::openClip),
                        of("file.saveClip", "Save Clip…", "ctrl alt S", null, "Save the timeline's clip as a clip file", tl::saveClip),
                        SEPARATOR,
                        of("file.loadRig", "Load Rig…", "ctrl L", null, null, f::loadRig),
                        of("file.saveRig", "Save Rig…", "ctrl shift L", null, null, f::saveRig),
                        SEPARATOR,
                        of("file.exportPng", "Export PNG…", "ctrl E", Icons.Kind.EXPORT_PNG,
                                "Export the posed character as a PNG with a transparent background", c.export()::exportPng),
                        of("file.exportAnimation", "Export Animation…", "ctrl shift E", Icons.Kind.EXPORT_ANIMATION,
                                "Export the clip (or the frames from one pose to another) as PNG frames, a GIF or a sprite sheet",
                                c.export()::exportAnimation),
                        of("file.exportEngines", "Export for Engines…", "ctrl alt E", null,
                                "Export the rig, mesh, weights, picture and clips as glTF, Spine or DragonBones",
                                c.export()::exportForEngines),
                        SEPARATOR,
                        of("file.quit", "Quit", "ctrl Q", null, null, f::quit))),
                new MenuSpec("Edit", KeyEvent.VK_D, List.of(
                        of("edit.undo", "Undo", "ctrl Z", Icons.Kind.UNDO, null, c::undo),
                        of("edit.redo", "Redo", "ctrl Y", Icons.Kind.REDO, null, c::redo).alsoKeys("ctrl shift Z"))),
                new MenuSpec("View", KeyEvent.VK_V, List.of(
                        of("view.bones", "Show Bones", "B", Icons.Kind.BONES, "Show or hide the bones",
                                () -> view.setShowBones(actions.selected("view.bones"))).toggle(view.showBones()),
                        of("view.wireframe", "Show Wireframe", "W", Icons.Kind.WIREFRAME, "Show or hide the mesh wireframe",
                                () -> view.setShowWireframe(actions.selected("view.wireframe"))).toggle(view.showWireframe()),
                        of("view.weights", "Show Weights", "H", Icons.Kind.HEATMAP,
                                "Show the weight map as a heat map: the selected bone's weights, or each vertex's main bone",
                                () -> view.setShowWeights(actions.selected("view.weights"))).toggle(false),
                        of("view.onion", "Onion Skin", "O", Icons.Kind.ONION,
                                "Show the poses of the keys before and after the playhead, faint behind the character",
                                () -> {
                                    view.onion().setShown(actions.selected("view.onion"));
                                    view.repaint();
                                }).toggle(false),
                        of("view.tintParts", "Tint Body Parts", "T", Icons.Kind.PARTS, "Show each body part in its own colour",
                                () -> c.model().parts().setTinted(!c.model().parts().tinted())).toggle(false),
                        SEPARATOR,
                        of("view.zoomIn", "Zoom In", "ctrl EQUALS", null, null, () -> view.zoom(1.25))
                                .alsoKeys("ctrl PLUS", "ctrl ADD"),
                        of("view.zoomOut", "Zoom Out", "ctrl MINUS", null, null, () -> view.zoom(1 / 1.25)).alsoKeys("ctrl SUBTRACT"),
                        of("view.fit", "Fit Picture", "ctrl 0", null, null, view::fitPicture),
                        of("view.actual", "Actual Size", "ctrl shift 0", null, null, view::actualSize))),
                new MenuSpec("Tools", KeyEvent.VK_T, List.of(
                        tool(c, "tool.camera", c.cameraTool, "C", Icons.Kind.CAMERA,
                                "Camera: drag to pan (the wheel zooms and the middle button pans with every tool)"),
                        tool(c, "tool.move", c.moveTool, "M", Icons.Kind.MOVE,
                                "Move bone positions: fit the skeleton by dragging control points and bones"),
                        tool(c, "tool.rotateCcw", c.rotateCcwTool, "Q", Icons.Kind.ROTATE_CCW,
                                "Rotate counter-clockwise: click a bone to turn it one step, drag to turn it freely"),
                        tool(c, "tool.rotateCw", c.rotateCwTool, "E", Icons.Kind.ROTATE_CW,
                                "Rotate clockwise: click a bone to turn it one step, drag to turn it freely"),
                        tool(c, "tool.paint", c.brushTool, "P", Icons.Kind.BRUSH,
                                "Paint weights: drag over the picture to paint the selected bone's weights (Shift erases, Ctrl smooths)"),
                        tool(c, "tool.ik", c.ikTool, "I", Icons.Kind.IK,
                                "IK: drag a hand, forearm, foot or shin and the limb follows (Shift: three bones)"),
                        tool(c, "tool.partBrush", c.partBrushTool, "A", Icons.Kind.PART_BRUSH,
                                "Part brush: press inside a body part and drag over the pixels it should take from another part"),
                        tool(c, "tool.cutParts", c.cutPartsTool, "X", Icons.Kind.CUT,
                                "Cut parts: draw a line where two body parts should meet, to separate them along it"),
                        of("tool.partLarger", "Larger Part Brush", "CLOSE_BRACKET", null,
                                "Make the part brush's or the cut tool's circle larger", () -> c.scalePartTool(1.25)),
                        of("tool.partSmaller", "Smaller Part Brush", "OPEN_BRACKET", null,
                                "Make the part brush's or the cut tool's circle smaller", () -> c.scalePartTool(0.8)),
                        SEPARATOR,
                        of("tool.step", "Rotation Step…", "ctrl shift T", null, "Degrees one click of a rotate tool turns a bone",
                                () -> askStep(c, step)))),
                new MenuSpec("Skeleton", KeyEvent.VK_K, List.of(
                        of("skeleton.add", "Add Child Bone", "ctrl N", null, "Add a bone hanging from the selected one", k::addBone)
                                .alsoKeys("INSERT"),
                        of("skeleton.delete", "Delete Bone", "DELETE", null,
                                "Delete the selected bone; its children re-attach to its parent", k::deleteBone),
                        of("skeleton.rename", "Rename Bone…", "F2", null, null, k::renameBone),
                        SEPARATOR,
                        of("skeleton.next", "Select Next Bone", "PAGE_DOWN", null, null, k::selectNext),
                        of("skeleton.previous", "Select Previous Bone", "PAGE_UP", null, null, k::selectPrevious),
                        of("skeleton.deselect", "Select No Bone", "ESCAPE", null, null, k::deselect),
                        SEPARATOR,
                        of("skeleton.autoFit", "Auto-fit", "ctrl F", null,
                                "Fit the 19-bone biped to the picture from its silhouette (one undo step)", k::autoFit),
                        of("skeleton.placeBiped", "Place Biped Over Picture", "ctrl shift B", null,
                                "Put the default 19-bone biped over the picture's opaque area", k::placeBiped))),
                new MenuSpec("Skinning", KeyEvent.VK_N, List.of(
                        of("skin.auto", "Auto Skinning", "ctrl B", Icons.Kind.SKINNING,
                                "Bind the picture to the skeleton with the chosen method and sigma", skin::autoSkinning),
                        SEPARATOR,
                        of("skin.gaussian", "Gaussian Skinning", "alt shift G", null,
                                "Each vertex follows nearby bones, weighted by a Gaussian of the straight distance",
                                () -> skin.chooseMethod(SkinningMethod.GAUSSIAN)).radio("method"),
                        of("skin.contour", "Contour Skinning", "alt shift C", null,
                                "Like Gaussian, but distances are measured inside the picture, so separate parts do not pull each other",
                                () -> skin.chooseMethod(SkinningMethod.CONTOUR)).radio("method"),
                        of("skin.binary", "Binary Skinning", "alt shift B", null,
                                "Each vertex follows only its nearest bone", () -> skin.chooseMethod(SkinningMethod.BINARY)).radio("method"),
                        of("skin.sigma", "Sigma…", "ctrl shift G", null, "Sigma in pixels: how far a bone's influence reaches",
                                skin::askSigma),
                        SEPARATOR,
                        of("skin.linear", "Linear Blending", "alt shift L", null,
                                "Blend the bones' motions linearly (bent joints lose area)",
                                () -> skin.chooseBlend(BlendMode.LINEAR)).radio("blend"),
                        of("skin.rigid", "Rigid Blending", "alt shift R", null,
                                "Blend the bones' rotations, so bent joints turn instead of collapsing",
                                () -> skin.chooseBlend(BlendMode.RIGID)).radio("blend"),
                        SEPARATOR,
                        of("skin.parts", "Body Parts", "alt shift P", Icons.Kind.PARTS,
                                "Cut the picture into body parts that move on their own, so a limb touching the body does not tear it",
                                () -> c.model().parts().setOn(!c.model().parts().on())).toggle(false))), // the state follows the model (undo)
                new MenuSpec("Pose", KeyEvent.VK_P, List.of(
                        of("pose.rest", "Reset to Rest Pose", "ctrl R", Icons.Kind.REST, "Back to the rest pose", p::resetPose),
                        SEPARATOR,
                        ActionSpec.placeholder(STORED_POSES),
                        SEPARATOR,
                        of("pose.mirror", "Mirror Pose", "ctrl M", null, "Swap left and right: the pose reflected about the vertical",
                                p::mirrorPose),
                        of("pose.save", "Save Pose…", "ctrl P", null, "Save the current pose to your pose folder", p::savePose),
                        SEPARATOR,
                        of("pose.ccw1", "Turn Selected Bone 1° Counter-clockwise", "LEFT", null, null, () -> p.rotateSelected(1))
                                .alsoKeys("UP"),
                        of("pose.cw1", "Turn Selected Bone 1° Clockwise", "RIGHT", null, null, () -> p.rotateSelected(-1))
                                .alsoKeys("DOWN"),
                        of("pose.ccw10", "Turn Selected Bone 10° Counter-clockwise", "shift LEFT", null, null,
                                () -> p.rotateSelected(10)).alsoKeys("shift UP"),
                        of("pose.cw10", "Turn Selected Bone 10° Clockwise", "shift RIGHT", null, null,
                                () -> p.rotateSelected(-10)).alsoKeys("shift DOWN"),
                        of("pose.angle", "Type Angle…", "ctrl T", null, "Type the selected bone's angle", focusAngle::run))),
                new MenuSpec("Timeline", KeyEvent.VK_L, List.of(
                        of("timeline.play", "Play / Pause", "SPACE", null, "Play the clip at its rate, or pause", tl::playPause),
                        of("timeline.start", "Go to Start", "HOME", null, "The playhead to 0 s", tl::toStart),
                        of("timeline.previous", "Previous Key", "COMMA", null, "The playhead to the key before it", tl::previousKey),
                        of("timeline.next", "Next Key", "PERIOD", null, "The playhead to the key after it", tl::nextKey),
                        SEPARATOR,
                        of("timeline.addKey", "Add Key at Playhead", "K", null,
                                "A key at the playhead holding the pose shown (replaces a key there)", tl::addKey),
                        of("timeline.deleteKey", "Delete Key at Playhead", "shift K", null, "Delete the key at the playhead",
                                tl::deleteKey))),
                new MenuSpec("Help", KeyEvent.VK_H, List.of(
                        of("help.quickStart", "Quick Start", "F1", null, null, c.help()::quickStart),
                        of("help.about", "About Posegen", "shift F1", null, null, c.help()::about))));
    }

    /** What a tool's row does: makes the tool the active one. */
    record SelectTool(Commands commands, Tool tool) implements EditorAction.Body {
        @Override
        public void run() {
            commands.setTool(tool);
        }
    }

    /** A tool's row: a toggle that selects the tool (its state follows the active tool). */
    private static ActionSpec tool(Commands c, String id, Tool t, String key, Icons.Kind icon, String tip) {
        return of(id, t.label(), key, icon, tip, new SelectTool(c, t)).toggle(false);
    }

    private static void askStep(Commands c, SpinnerNumberModel step) {
        String s = c.prompts().askText("Rotation step", "Degrees one click of a rotate tool turns a bone:",
                Commands.degrees(step.getNumber().doubleValue()));
        if (s != null) {
            step.setValue(Numbers.positive(s, "rotation step"));
        }
    }
}
