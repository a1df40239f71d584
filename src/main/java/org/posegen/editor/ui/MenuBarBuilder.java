package org.posegen.editor.ui;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Function;

import javax.swing.Action;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JRadioButtonMenuItem;

/**
 * Makes the menu bar from the {@link ActionTable}: a menu per table entry, an item per row (a check
 * box for toggles, radio items per group), and for a placeholder row the items made at run time
 * (the stored poses; a null among them is a separator), which {@link #refill} replaces when they change. Runs on the event thread.
 */
final class MenuBarBuilder {
    private final ActionRegistry actions;
    private final Function<String, List<Action>> placeholders;
    private final Map<JMenu, ActionTable.MenuSpec> specs = new HashMap<>();

    /**
     * @param actions      the actions by id
     * @param placeholders the actions a placeholder row stands for, by its id (an empty list for none)
     */
    MenuBarBuilder(ActionRegistry actions, Function<String, List<Action>> placeholders) {
        this.actions = actions;
        this.placeholders = placeholders;
    }

    /** The menu bar of all the table's menus. */
    JMenuBar build(List<ActionTable.MenuSpec> menus) {
        JMenuBar bar = new EditorMenuBar();
        for (ActionTable.MenuSpec m : menus) {
            JMenu menu = new JMenu(m.title());
            menu.setMnemonic(m.mnemonic());
            specs.put(menu, m);
            refill(menu);
            bar.add(menu);
        }
        return bar;
    }

    /** Makes a menu's items again (after the stored poses changed). */
    void refill(JMenu menu) {
        menu.removeAll();
        Map<String, ButtonGroup> groups = new HashMap<>();
        boolean separatorDue = false;
        for (ActionSpec s : specs.get(menu).rows()) {
            switch (s.kind()) {
                case SEPARATOR -> separatorDue = menu.getMenuComponentCount() > 0;
                case PLACEHOLDER -> {
                    List<Action> made = placeholders.apply(s.id());
                    for (Action a : made) {
                        if (a == null) { // a separator inside the made items
                            separatorDue = true;
                            continue;
                        }
                        if (separatorDue) {
                            menu.addSeparator();
                            separatorDue = false;
                        }
                        menu.add(new JMenuItem(a));
                    }
                }
                default -> {
                    if (separatorDue) {
                        menu.addSeparator();
                        separatorDue = false;
                    }
                    menu.add(item(s, groups));
                }
            }
        }
    }

    private JMenuItem item(ActionSpec s, Map<String, ButtonGroup> groups) {
        EditorAction a = actions.get(s.id());
        JMenuItem item = switch (s.kind()) {
            case TOGGLE -> new JCheckBoxMenuItem(a);
            case RADIO -> {
                JRadioButtonMenuItem r = new JRadioButtonMenuItem(a);
                groups.computeIfAbsent(s.group(), g -> new ButtonGroup()).add(r);
                yield r;
            }
            default -> new JMenuItem(a);
        };
        item.setIcon(null);
        return item;
    }
}
