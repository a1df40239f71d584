package org.posegen.editor.ui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;

import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JSpinner;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingConstants;
import javax.swing.UIManager;

/**
 * The editor's two toolbars, laid out from actions of the {@link ActionTable} by id: the top one
 * (camera and view toggles, import, skinning controls, pose buttons, exports, undo and redo) and the
 * right one (the posing and fitting tools and the rotation step). Buttons are named after their
 * action's id, so GUI tests find them. Runs on the event thread.
 */
final class ToolBars {
    private ToolBars() {
    }

    /** The toolbar above the view. */
    static JToolBar top(ActionRegistry actions, Commands c, SkinningControls skin, PoseButtons poses) {
        JToolBar t = new JToolBar("Tools");
        t.setFloatable(false);
        t.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
        t.add(toggleButton(actions.tools().get(c.cameraTool)));
        t.add(toggleButton(actions.get("view.bones")));
        t.add(toggleButton(actions.get("view.wireframe")));
        t.add(toggleButton(actions.get("view.weights")));
        t.add(toggleButton(actions.get("view.tintParts")));
        t.addSeparator();
        t.add(button(actions.get("file.import"), "Import picture"));
        t.addSeparator();
        t.add(button(actions.get("skin.auto"), "Auto skinning"));
        skin.addTo(t);
        t.addSeparator();
        JLabel pl = new JLabel("Poses");
        pl.setBorder(BorderFactory.createEmptyBorder(0, 2, 0, 4));
        t.add(pl);
        t.add(poses.panel());
        t.addSeparator();
        t.add(button(actions.get("file.exportPng"), "Export PNG"));
        t.add(button(actions.get("file.exportAnimation"), "Export animation"));
        t.add(Box.createHorizontalGlue());
        t.add(button(actions.get("edit.undo"), null));
        t.add(button(actions.get("edit.redo"), null));
        return t;
    }

    /** The vertical toolbar right of the view. */
    static JToolBar right(ActionRegistry actions, Commands c, SpinnerNumberModel stepModel) {
        JToolBar t = new JToolBar("Posing", SwingConstants.VERTICAL);
        t.setFloatable(false);
        t.setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(0, 1, 0, 1, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(6, 4, 6, 4)));
        t.add(bigToggleButton(actions.tools().get(c.rotateCcwTool), Icons.Kind.ROTATE_CCW));
        t.add(bigToggleButton(actions.tools().get(c.rotateCwTool), Icons.Kind.ROTATE_CW));
        t.add(bigToggleButton(actions.tools().get(c.moveTool), Icons.Kind.MOVE));
        t.add(bigToggleButton(actions.tools().get(c.ikTool), Icons.Kind.IK));
        t.add(bigToggleButton(actions.tools().get(c.brushTool), Icons.Kind.BRUSH));
        t.addSeparator();
        t.add(bigToggleButton(actions.tools().get(c.partBrushTool), Icons.Kind.PART_BRUSH));
        t.add(bigToggleButton(actions.tools().get(c.cutPartsTool), Icons.Kind.CUT));
        t.addSeparator();
        JLabel l = new JLabel("Step");
        l.setAlignmentX(Component.CENTER_ALIGNMENT);
        l.setFont(l.getFont().deriveFont(Font.PLAIN, l.getFont().getSize2D() - 1));
        t.add(l);
        JSpinner step = new JSpinner(stepModel);
        step.setName("tool.stepSpinner");
        step.setEditor(new JSpinner.NumberEditor(step, "0.#°"));
        step.setToolTipText("Degrees one click of a rotate tool turns a bone");
        Dimension d = step.getPreferredSize();
        step.setMaximumSize(new Dimension(64, d.height));
        step.setPreferredSize(new Dimension(64, d.height));
        step.setAlignmentX(Component.CENTER_ALIGNMENT);
        stepModel.addChangeListener(e -> c.view().setRotationStep(Math.toRadians(stepModel.getNumber().doubleValue())));
        t.add(step);
        t.add(Box.createVerticalGlue());
        return t;
    }

    /** A toggle button with a larger icon, for the right toolbar. */
    static JToggleButton bigToggleButton(EditorAction a, Icons.Kind icon) {
        JToggleButton b = toggleButton(a);
        b.setIcon(Icons.of(icon, 28));
        return b;
    }

    /** A toolbar toggle button showing only the action's icon. */
    static JToggleButton toggleButton(EditorAction a) {
        JToggleButton b = new JToggleButton(a);
        b.setHideActionText(true);
        b.setFocusable(false);
        b.setName((String) a.getValue("id"));
        return b;
    }

    /** A toolbar button with the given text, or only the icon when {@code text} is null. */
    static JButton button(EditorAction a, String text) {
        JButton b = new JButton(a);
        b.setFocusable(false);
        b.setName((String) a.getValue("id"));
        if (text == null) {
            b.setHideActionText(true);
        } else {
            b.setText(text);
        }
        return b;
    }
}
