package org.posegen.editor.ui;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import javax.swing.Icon;
import javax.swing.JComponent;
import javax.swing.KeyStroke;

import org.posegen.editor.tools.Tool;

/**
 * The actions made from the {@link ActionTable}, by id, in menu order; also the rows they were
 * made from, and the extra key bindings. Actions made at run time (the stored poses) are added and
 * removed here too. Runs on the event thread.
 */
final class ActionRegistry {
    private final Reporter reporter;
    private final Map<String, EditorAction> actions = new LinkedHashMap<>();
    private final Map<String, ActionSpec> specs = new LinkedHashMap<>();
    private final Map<Tool, EditorAction> tools = new LinkedHashMap<>();
    private final List<ActionTable.MenuSpec> menus = new ArrayList<>();

    /** @param reporter where the actions report failures */
    ActionRegistry(Reporter reporter) {
        this.reporter = reporter;
    }

    /** Makes the actions of every row of the menus. */
    void addAll(List<ActionTable.MenuSpec> table) {
        menus.addAll(table);
        for (ActionTable.MenuSpec m : table) {
            for (ActionSpec s : m.rows()) {
                if (s.isAction()) {
                    add(s);
                }
            }
        }
    }

    /** Makes one row's action. */
    EditorAction add(ActionSpec s) {
        if (actions.containsKey(s.id())) {
            throw new IllegalArgumentException("two actions with the id " + s.id());
        }
        Icon icon = s.icon() == null ? null : Icons.of(s.icon());
        EditorAction a = new EditorAction(s.name(), s.keyStroke(), icon, s.tip(), reporter, s.body());
        a.putValue("id", s.id());
        if (s.kind() != ActionSpec.Kind.PLAIN) {
            a.toggle(s.selected());
        }
        if (s.body() instanceof ActionTable.SelectTool st) {
            tools.put(st.tool(), a);
        }
        actions.put(s.id(), a);
        specs.put(s.id(), s);
        return a;
    }

    /** Removes the actions whose id starts with {@code prefix}. */
    void removeStartingWith(String prefix) {
        actions.keySet().removeIf(k -> k.startsWith(prefix));
        specs.keySet().removeIf(k -> k.startsWith(prefix));
    }

    /** An action by id. @throws IllegalArgumentException for an unknown id */
    EditorAction get(String id) {
        EditorAction a = actions.get(id);
        if (a == null) {
            throw new IllegalArgumentException("no action " + id + " (known: " + actions.keySet() + ")");
        }
        return a;
    }

    /** Whether a toggle action is on. */
    boolean selected(String id) {
        return get(id).isSelected();
    }

    /** The row an action was made from. */
    ActionSpec spec(String id) {
        get(id);
        return specs.get(id);
    }

    /** All actions by id, in menu order. */
    Map<String, EditorAction> all() {
        return Collections.unmodifiableMap(actions);
    }

    /** The table's menus the actions were made from. */
    List<ActionTable.MenuSpec> menus() {
        return Collections.unmodifiableList(menus);
    }

    /** The tool actions, by tool. */
    Map<Tool, EditorAction> tools() {
        return Collections.unmodifiableMap(tools);
    }

    /** Binds every row's extra keys in the window (the accelerators come with the menu items). */
    void bindExtraKeys(JComponent root) {
        for (ActionSpec s : specs.values()) {
            for (KeyStroke ks : s.extraKeyStrokes()) {
                root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(ks, s.id());
                root.getActionMap().put(s.id(), actions.get(s.id()));
            }
        }
    }
}
