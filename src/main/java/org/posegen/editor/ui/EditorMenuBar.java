package org.posegen.editor.ui;

import java.awt.KeyboardFocusManager;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;

import javax.swing.JMenuBar;
import javax.swing.KeyStroke;
import javax.swing.text.JTextComponent;

/**
 * The window's menu bar: its accelerators fire from anywhere in the window, except a plain letter or
 * digit (no Ctrl, Alt or Meta) while an editable text field has the focus: that key is typed into the
 * field. (Swing would otherwise both type the letter and run the menu item, and a check box item
 * would flip its state.) Runs on the event thread.
 */
final class EditorMenuBar extends JMenuBar {
    @Override
    protected boolean processKeyBinding(KeyStroke ks, KeyEvent e, int condition, boolean pressed) {
        if (belongsToTextField(ks)) {
            return false;
        }
        return super.processKeyBinding(ks, e, condition, pressed);
    }

    /** True for a plain letter or digit while an editable text component has the focus. */
    static boolean belongsToTextField(KeyStroke ks) {
        int commands = InputEvent.CTRL_DOWN_MASK | InputEvent.ALT_DOWN_MASK | InputEvent.META_DOWN_MASK
                | InputEvent.ALT_GRAPH_DOWN_MASK
                | InputEvent.CTRL_MASK | InputEvent.ALT_MASK | InputEvent.META_MASK;
        if ((ks.getModifiers() & commands) != 0) {
            return false;
        }
        int code = ks.getKeyCode();
        boolean printable = (code >= KeyEvent.VK_A && code <= KeyEvent.VK_Z)
                || (code >= KeyEvent.VK_0 && code <= KeyEvent.VK_9)
                || (code == KeyEvent.VK_UNDEFINED && ks.getKeyChar() != KeyEvent.CHAR_UNDEFINED);
        return printable && KeyboardFocusManager.getCurrentKeyboardFocusManager().getFocusOwner()
                instanceof JTextComponent t && t.isEditable();
    }
}
