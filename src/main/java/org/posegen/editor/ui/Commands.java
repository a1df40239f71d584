package org.posegen.editor.ui;

import java.awt.Window;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;

import org.posegen.editor.EditorSession;
import org.posegen.editor.RecentFolders;
import org.posegen.editor.document.Mode;
import org.posegen.editor.tools.CameraTool;
import org.posegen.editor.tools.IkTool;
import org.posegen.editor.tools.MoveTool;
import org.posegen.editor.tools.PartBrushTool;
import org.posegen.editor.tools.PartCutTool;
import org.posegen.editor.tools.PartTool;
import org.posegen.editor.tools.RotateTool;
import org.posegen.editor.tools.Tool;
import org.posegen.editor.tools.WeightBrushTool;

/**
 * What the editor's actions do, grouped by menu: {@link #file()}, {@link #skeleton()},
 * {@link #skinning()}, {@link #pose()}, {@link #export()}, {@link #help()}; this class holds what
 * they share (the session, the view, the prompts, the status line, the tools, the dialogs' folders)
 * and the Edit and Tools menus' few commands. Runs on the event thread; failures propagate to the
 * calling {@link EditorAction}, which reports them.
 */
final class Commands {
    final CameraTool cameraTool = new CameraTool();
    final MoveTool moveTool = new MoveTool();
    final RotateTool rotateCcwTool = new RotateTool(true);
    final RotateTool rotateCwTool = new RotateTool(false);
    final WeightBrushTool brushTool = new WeightBrushTool();
    final IkTool ikTool = new IkTool();
    final PartBrushTool partBrushTool = new PartBrushTool();
    final PartCutTool cutPartsTool = new PartCutTool();

    private final EditorSession model;
    private final SceneView view;
    private final Prompts prompts;
    private final List<Runnable> toolListeners = new ArrayList<>();
    private final RecentFolders folders = RecentFolders.forUser();
    private Consumer<String> status = s -> { };
    private Window window;
    private RotateTool lastRotateTool = rotateCcwTool;

    private final FileCommands file = new FileCommands(this);
    private final SkeletonCommands skeleton = new SkeletonCommands(this);
    private final SkinningCommands skinning = new SkinningCommands(this);
    private final PoseCommands pose;
    private final ExportCommands export = new ExportCommands(this);
    private final HelpCommands help = new HelpCommands(this);
    private final TimelineCommands timeline;

    Commands(EditorSession model, SceneView view, Prompts prompts) {
        this.model = model;
        this.view = view;
        this.prompts = prompts;
        this.pose = new PoseCommands(this);
        this.timeline = new TimelineCommands(this);
    }

    FileCommands file() {
        return file;
    }

    SkeletonCommands skeleton() {
        return skeleton;
    }

    SkinningCommands skinning() {
        return skinning;
    }

    PoseCommands pose() {
        return pose;
    }

    ExportCommands export() {
        return export;
    }

    HelpCommands help() {
        return help;
    }

    TimelineCommands timeline() {
        return timeline;
    }

    // ------------------------------------------------------------------ what the groups share

    EditorSession model() {
        return model;
    }

    SceneView view() {
        return view;
    }

    Prompts prompts() {
        return prompts;
    }

    Window window() {
        return window;
    }

    void setWindow(Window w) {
        this.window = w;
    }

    void setStatus(Consumer<String> s) {
        this.status = s;
    }

    /** Shows a message in the status bar. */
    void status(String message) {
        status.accept(message);
    }

    /** Where each kind of file dialog starts. */
    RecentFolders folders() {
        return folders;
    }

    /** The folder a dialog opening this kind of file starts in (see {@link RecentFolders#folderFor}). */
    Path openFolder(RecentFolders.Kind kind) {
        return folders.folderFor(kind, RecentFolders.Purpose.OPEN, model.projectFile(), model.document().picturePath());
    }

    /** The folder a dialog saving this kind of file starts in: never the installation's assets or poses. */
    Path saveFolder(RecentFolders.Kind kind) {
        return folders.folderFor(kind, RecentFolders.Purpose.SAVE, model.projectFile(), model.document().picturePath());
    }

    /** The name saved and exported files are derived from: the project's, else the picture's. */
    String baseName() {
        Path base = model.projectFile() != null ? model.projectFile() : model.document().picturePath();
        return base == null ? "posegen" : stem(base);
    }

    // ------------------------------------------------------------------ Tools menu

    List<Tool> tools() {
        return List.of(cameraTool, moveTool, rotateCcwTool, rotateCwTool, brushTool, ikTool, partBrushTool, cutPartsTool);
    }

    void addToolListener(Runnable r) {
        toolListeners.add(r);
    }

    void setTool(Tool t) {
        if (t instanceof RotateTool r) {
            lastRotateTool = r;
        }
        view.setTool(t);
        if (t == partBrushTool || t == cutPartsTool) {
            model.parts().setTinted(true); // the part tools need to see the parts
        }
        toolListeners.forEach(Runnable::run);
    }

    /** Makes the active part tool's circle larger or smaller by {@code factor} (the keys ] and [). */
    void scalePartTool(double factor) {
        if (view.tool() instanceof PartTool t) {
            t.setRadiusPx(t.brushRadiusPx() * factor);
            view.repaint();
            status(t.hint(view));
        } else {
            status("[ and ] size the part brush and the cut tool (the weight brush's radius is in the bone panel)");
        }
    }

    /** The rotate tool used last (posing goes back to it). */
    RotateTool lastRotateTool() {
        return lastRotateTool;
    }

    /** Keeps the active tool in step when the model's mode changes by itself (undo, a pose loaded). */
    void followMode() {
        Tool t = view.tool();
        if (model.mode() == Mode.FIT && (t instanceof RotateTool || t == ikTool)) {
            setTool(moveTool);
        } else if (model.mode() == Mode.POSE && t.mode() == Mode.FIT) { // the move tool, the part tools
            setTool(lastRotateTool);
        }
    }

    void selectBone(int b) {
        model.selectBone(b);
    }

    // ------------------------------------------------------------------ Edit menu

    void undo() {
        view.cancelGesture();
        model.undo();
    }

    void redo() {
        view.cancelGesture();
        model.redo();
    }

    /** Frees the offscreen renderer. */
    void close() {
        export.close();
    }

    static String stem(Path p) {
        String n = p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }

    /** A number for display without needless decimals: 3, 2.5, 0.125. */
    static String degrees(double d) {
        java.text.DecimalFormat f = new java.text.DecimalFormat("0.###", java.text.DecimalFormatSymbols.getInstance(Locale.ROOT));
        return f.format(d);
    }
}
