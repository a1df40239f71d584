package org.posegen.editor.ui;

import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;

import javax.swing.AbstractAction;
import javax.swing.Icon;
import javax.swing.KeyStroke;

/**
 * The base of every editor action: {@link #actionPerformed} is final, runs the body and reports any
 * failure to the user in a dialog (bad files name the file and the problem), so no action can leave
 * an exception unexplained. Menus, toolbars and key bindings all share these objects.
 */
public final class EditorAction extends AbstractAction {
    /** The work an action does; it may throw. */
    @FunctionalInterface
    public interface Body {
        void run() throws Exception;
    }

    private final Body body;
    private final Reporter reporter;

    /**
     * @param name        menu text
     * @param accelerator key shortcut, or null
     * @param icon        toolbar icon, or null
     * @param tooltip     toolbar tooltip (the shortcut is appended), or null for the name
     */
    public EditorAction(String name, KeyStroke accelerator, Icon icon, String tooltip, Reporter reporter, Body body) {
        super(name, icon);
        this.body = body;
        this.reporter = reporter;
        if (accelerator != null) {
            putValue(ACCELERATOR_KEY, accelerator);
        }
        String tip = tooltip == null ? name : tooltip;
        if (accelerator != null) {
            tip += " (" + describe(accelerator) + ")";
        }
        putValue(SHORT_DESCRIPTION, tip);
    }

    /** Makes the action a toggle whose state shows in check boxes and toggle buttons. */
    public EditorAction toggle(boolean selected) {
        putValue(SELECTED_KEY, selected);
        return this;
    }

    public boolean isSelected() {
        return Boolean.TRUE.equals(getValue(SELECTED_KEY));
    }

    public void setSelected(boolean s) {
        putValue(SELECTED_KEY, s);
    }

    @Override
    public final void actionPerformed(ActionEvent e) {
        try {
            body.run();
        } catch (Throwable t) { // report everything: an action must never fail silently
            reporter.failed(String.valueOf(getValue(NAME)).replace("…", ""), t);
        }
    }

    /** Runs the action as if chosen from its menu (for tests and code paths such as drag and drop). */
    public void perform() {
        actionPerformed(new ActionEvent(this, ActionEvent.ACTION_PERFORMED, String.valueOf(getValue(NAME))));
    }

    /** "Ctrl+Shift+S" for a key stroke. */
    static String describe(KeyStroke ks) {
        String mods = KeyEvent.getModifiersExText(ks.getModifiers());
        String key = KeyEvent.getKeyText(ks.getKeyCode());
        return mods.isEmpty() ? key : mods + "+" + key;
    }
}
