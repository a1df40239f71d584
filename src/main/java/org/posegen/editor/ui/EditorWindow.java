package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import javax.swing.Action;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;

import org.posegen.editor.Change;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.editor.tools.Tool;

/**
 * The editor window: the menu bar and the two toolbars made from the {@link ActionTable}, the view,
 * the bone panel and the status bar, wired to the session's changes. Every command is an
 * {@link EditorAction} from the table, shared by menu, toolbar and keys; what the commands do is in
 * {@link Commands} and its per-menu groups. Runs on the event thread.
 */
public final class EditorWindow extends JFrame {
    private final EditorSession model;
    private final SceneView view;
    private final Commands commands;
    private final StatusBar status;
    private final BonePanel bonePanel;
    private final Prompts prompts;
    private Prompts promptTarget;
    private final ActionRegistry actions;
    private final SkinningControls skinning;
    private final PoseButtons poseButtons;
    private final JMenu poseMenu;
    private final TimelinePanel timeline;
    private final MenuBarBuilder menus;
    private final FileDrop drop;
    private final SpinnerNumberModel stepModel = new SpinnerNumberModel(3.0, 0.1, 90.0, 0.5);
    private Runnable onClosed = () -> { };

    public EditorWindow(EditorSession model) {
        super("Posegen");
        this.model = model;
        this.promptTarget = new SwingPrompts(this, Path.of(System.getProperty("user.home")));
        this.prompts = (Prompts) java.lang.reflect.Proxy.newProxyInstance(Prompts.class.getClassLoader(),
                new Class<?>[]{Prompts.class}, (proxy, m, args) -> {
                    try {
                        return m.invoke(promptTarget, args);
                    } catch (java.lang.reflect.InvocationTargetException e) {
                        throw e.getCause();
                    }
                });
        this.view = new SceneView(model, null, prompts);
        this.commands = new Commands(model, view, prompts);
        commands.setWindow(this);
        view.setTool(model.mode() == Mode.FIT ? commands.moveTool : commands.rotateCcwTool);
        this.status = new StatusBar(model, view);
        commands.setStatus(status::showMessage);

        this.actions = new ActionRegistry(prompts);
        this.skinning = new SkinningControls(commands, actions);
        List<ActionTable.MenuSpec> table = ActionTable.menus(commands, skinning, actions, stepModel, this::focusAngle);
        actions.addAll(table);
        commands.help().setActions(actions);
        this.poseButtons = new PoseButtons(commands, actions);
        poseButtons.rebuild();
        this.menus = new MenuBarBuilder(actions,
                id -> id.equals(ActionTable.STORED_POSES) ? poseButtons.menuItems() : List.<Action>of());
        JMenuBar bar = menus.build(table);
        this.poseMenu = bar.getMenu(table.indexOf(table.stream().filter(m -> m.title().equals("Pose")).findFirst().orElseThrow()));
        setJMenuBar(bar);

        this.bonePanel = new BonePanel(model, commands, actions.get("skeleton.add"), actions.get("skeleton.delete"));
        bonePanel.addSection("Weight brush", BonePanel.brushSection(commands.brushTool.settings(), () -> {
            status.refresh();
            view.repaint(); // the brush outline takes the new radius
        }));
        JPanel center = new JPanel(new BorderLayout());
        JPanel viewColumn = new JPanel(new BorderLayout()); // the view with the timeline under it
        viewColumn.add(view.component(), BorderLayout.CENTER);
        view.onion().setSkin(commands.timeline().onion());
        this.timeline = new TimelinePanel(model, commands.timeline(), actions);
        viewColumn.add(timeline, BorderLayout.SOUTH);
        center.add(viewColumn, BorderLayout.CENTER);
        JPanel east = new JPanel(new BorderLayout());
        east.add(ToolBars.right(actions, commands, stepModel), BorderLayout.WEST);
        east.add(bonePanel, BorderLayout.CENTER);
        center.add(east, BorderLayout.EAST);
        getContentPane().add(ToolBars.top(actions, commands, skinning, poseButtons), BorderLayout.NORTH);
        getContentPane().add(center, BorderLayout.CENTER);
        getContentPane().add(status, BorderLayout.SOUTH);
        actions.bindExtraKeys(getRootPane());
        this.drop = new FileDrop(commands, prompts);
        drop.install(getRootPane(), view.component());

        model.addListener(c -> {
            if (c.contains(Change.DOCUMENT) || c.contains(Change.PICTURE)) {
                updateTitle();
                updateUndo();
                actions.get("skin.parts").setSelected(model.parts().on()); // undo, a project opened
            }
            if (c.contains(Change.POSE)) {
                actions.get("view.tintParts").setSelected(model.parts().tinted());
            }
            if (c.contains(Change.MODE)) {
                commands.followMode();
            }
            if (c.contains(Change.SETTINGS) || c.contains(Change.RIG)) {
                skinning.update();
            }
            if (c.contains(Change.SELECTION)) {
                updateSelectionActions();
            }
        });
        commands.addToolListener(this::updateToolButtons);
        commands.pose().addLibraryListener(() -> {
            poseButtons.rebuild();
            menus.refill(poseMenu);
        });
        view.addViewListener(status::refresh);

        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                actions.get("file.quit").perform();
            }

            @Override
            public void windowClosed(WindowEvent e) {
                commands.close();
                view.destroy();
                model.close();
                onClosed.run();
            }

            @Override
            public void windowOpened(WindowEvent e) {
                view.component().requestFocusInWindow(); // shortcuts go to the editor, not to a list
            }
        });
        updateTitle();
        updateUndo();
        skinning.update();
        updateToolButtons();
        updateSelectionActions();
        setMinimumSize(new Dimension(900, 600));
        setSize(1500, 940);
        setLocationByPlatform(true);
    }

    // ------------------------------------------------------------------ accessors (also for tests)

    public EditorSession model() {
        return model;
    }

    public SceneView view() {
        return view;
    }

    Commands commands() {
        return commands;
    }

    /** An action by id ("file.import", "edit.undo", "pose.stored.wave", ...). */
    public EditorAction action(String id) {
        return actions.get(id);
    }

    /** All actions by id, in menu order. */
    public Map<String, EditorAction> actions() {
        return actions.all();
    }

    /** The actions with the table rows they were made from. */
    ActionRegistry actionRegistry() {
        return actions;
    }

    /** Replaces what the window asks the user (GUI tests script the answers). */
    public void setPrompts(Prompts p) {
        promptTarget = p;
    }

    /** Run after the window is closed and its resources are freed. */
    public void setOnClosed(Runnable r) {
        onClosed = r;
    }

    /** Shows a message in the status bar for a few seconds. */
    public void showStatus(String message) {
        status.showMessage(message);
    }

    TimelinePanel timeline() {
        return timeline;
    }

    BonePanel bonePanel() {
        return bonePanel;
    }

    StatusBar statusBar() {
        return status;
    }

    /** Handles a file dropped onto the window (as drag and drop does). */
    void dropped(Path f) {
        drop.dropped(f);
    }

    // ------------------------------------------------------------------ state shown

    private void focusAngle() {
        if (model.selectedBone() < 0) {
            throw new IllegalStateException("select a bone first");
        }
        Component c = findByName(bonePanel, "bone.angle");
        if (c instanceof JSpinner sp && sp.getEditor() instanceof JSpinner.DefaultEditor de) {
            de.getTextField().requestFocusInWindow();
            de.getTextField().selectAll();
        }
    }

    static Component findByName(Component root, String name) {
        if (name.equals(root.getName())) {
            return root;
        }
        if (root instanceof java.awt.Container ct) {
            for (Component ch : ct.getComponents()) {
                Component f = findByName(ch, name);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }

    private void updateTitle() {
        String name = commands.file().documentName();
        if (model.projectFile() == null && model.document().picturePath() != null) {
            name = "Untitled (" + model.document().picturePath().getFileName() + ")";
        }
        setTitle("Posegen — " + name + (model.isDirty() ? " *" : ""));
    }

    private void updateUndo() {
        EditorAction u = actions.get("edit.undo");
        EditorAction r = actions.get("edit.redo");
        u.setEnabled(model.canUndo());
        r.setEnabled(model.canRedo());
        u.putValue(Action.NAME, model.undoName());
        r.putValue(Action.NAME, model.redoName());
        u.putValue(Action.SHORT_DESCRIPTION, model.undoName() + " (" + QuickStart.keys(actions, "edit.undo") + ")");
        r.putValue(Action.SHORT_DESCRIPTION, model.redoName() + " (" + QuickStart.keys(actions, "edit.redo") + ")");
    }

    private void updateToolButtons() {
        for (Map.Entry<Tool, EditorAction> e : actions.tools().entrySet()) {
            e.getValue().setSelected(e.getKey() == view.tool());
        }
        status.refresh();
    }

    private void updateSelectionActions() {
        boolean has = model.selectedBone() >= 0;
        for (String id : new String[]{"skeleton.add", "skeleton.delete", "skeleton.rename", "pose.angle"}) {
            actions.get(id).setEnabled(has);
        }
    }
}
