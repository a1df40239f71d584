package org.posegen.editor.ui;

import java.awt.FlowLayout;
import java.awt.Font;
import java.util.ArrayList;
import java.util.List;

import javax.swing.Action;
import javax.swing.JButton;
import javax.swing.JPanel;

import org.posegen.editor.PoseLibrary;

/**
 * The stored poses as actions (Ctrl+1 … Ctrl+9 for the first nine), as the toolbar's pose buttons
 * and as the Pose menu's items at the table's {@link ActionTable#STORED_POSES} place; made again
 * whenever the pose library changes. The user's own poses show in italics after the installation's.
 * Runs on the event thread.
 */
final class PoseButtons {
    private static final String PREFIX = ActionTable.STORED_POSES + ".";

    private final Commands commands;
    private final ActionRegistry actions;
    private final JPanel panel = new JPanel(new FlowLayout(FlowLayout.LEFT, 2, 0));
    private final List<Action> menuItems = new ArrayList<>();

    PoseButtons(Commands commands, ActionRegistry actions) {
        this.commands = commands;
        this.actions = actions;
        panel.setOpaque(false);
    }

    /** The toolbar's panel of pose buttons. */
    JPanel panel() {
        return panel;
    }

    /** The stored poses' actions for the Pose menu (null: a separator before the user's own). */
    List<Action> menuItems() {
        return menuItems;
    }

    /** Makes the actions and buttons again from the pose library. */
    void rebuild() {
        panel.removeAll();
        menuItems.clear();
        actions.removeStartingWith(PREFIX);
        panel.add(ToolBars.button(actions.get("pose.rest"), "Rest"));
        int n = 0;
        boolean userSeparator = false;
        for (PoseLibrary.Entry e : commands.pose().poses()) {
            n++;
            String key = n <= 9 ? "ctrl " + n : null;
            String tip = (e.user() ? "Your pose " : "Stored pose ") + e.file().getFileName() + " (" + e.file().getParent() + ")";
            EditorAction a = actions.add(ActionSpec.of(PREFIX + e.name() + (e.user() ? ".user" : ""), e.label(), key, null, tip,
                    () -> commands.pose().loadPose(e)));
            JButton b = new JButton(a);
            b.setFocusable(false);
            b.setName("pose." + e.name());
            b.putClientProperty("JButton.buttonType", "toolBarButton");
            if (e.user()) {
                b.setFont(b.getFont().deriveFont(Font.ITALIC));
                if (!userSeparator) {
                    menuItems.add(null);
                    userSeparator = true;
                }
            }
            panel.add(b);
            menuItems.add(a);
        }
        panel.revalidate();
        panel.repaint();
    }
}
