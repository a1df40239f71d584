package org.posegen.editor.ui;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;

import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.JList;
import javax.swing.JScrollPane;
import javax.swing.KeyStroke;
import javax.swing.ListModel;
import javax.swing.ListSelectionModel;
import javax.swing.text.Position;

/**
 * The list of bone names. A bone is picked with the mouse; the keyboard stays with the editor's
 * shortcuts even while the list has the focus (as it has right after a click): the arrow keys turn
 * the selected bone, Page Up/Down select the previous/next bone, and letters such as H or B toggle
 * views instead of jumping to the first bone with that letter.
 */
final class BoneList extends JList<String> {
    private static final int[] EDITOR_KEYS = {KeyEvent.VK_LEFT, KeyEvent.VK_RIGHT, KeyEvent.VK_UP, KeyEvent.VK_DOWN,
            KeyEvent.VK_KP_LEFT, KeyEvent.VK_KP_RIGHT, KeyEvent.VK_KP_UP, KeyEvent.VK_KP_DOWN,
            KeyEvent.VK_PAGE_UP, KeyEvent.VK_PAGE_DOWN};

    BoneList(ListModel<String> names) {
        super(names);
        setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        // "none" has no action: the key goes on to the window's bindings (the editor's actions).
        leaveEditorKeys(getInputMap(JComponent.WHEN_FOCUSED));
    }

    /** The list in a scroll pane that, too, leaves the editor's keys alone (it scrolls on arrow keys otherwise). */
    JScrollPane inScrollPane() {
        JScrollPane pane = new JScrollPane(this);
        leaveEditorKeys(pane.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT));
        return pane;
    }

    private static void leaveEditorKeys(InputMap keys) {
        for (int code : EDITOR_KEYS) {
            for (int mods : new int[]{0, InputEvent.SHIFT_DOWN_MASK, InputEvent.CTRL_DOWN_MASK,
                    InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK}) {
                keys.put(KeyStroke.getKeyStroke(code, mods), "none");
            }
        }
    }

    /** No type-ahead: a typed letter is an editor shortcut, not a search for a bone name. */
    @Override
    public int getNextMatch(String prefix, int startIndex, Position.Bias bias) {
        return -1;
    }
}
