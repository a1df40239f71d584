package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import javax.swing.JComboBox;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;

import org.junit.jupiter.api.Test;
import org.posegen.skinning.SkinningMethod;

/**
 * The editor's action table as the user meets it: every row is in a menu, no two commands share a
 * key, Help ▸ Quick Start names every key the table has, and typed letters never reach the
 * skinning lists (B shows the bones; it never picks "Binary" and re-binds the picture).
 */
class ActionTableGuiTest extends DefaultWindowGuiTest {
    @Test
    void everyKeyOfTheTableIsInTheQuickStart() {
        ActionRegistry actions = GuiDriver.get(() -> gui.window.actionRegistry());
        String text = GuiDriver.get(() -> QuickStart.text(actions));
        List<String> missing = new ArrayList<>();
        for (ActionTable.MenuSpec m : actions.menus()) {
            for (ActionSpec s : m.rows()) {
                if (s.isAction() && s.key() != null && !text.contains(s.name().replace("…", "") + " " + QuickStart.keys(actions, s.id()))) {
                    missing.add(s.id() + " (" + QuickStart.keys(actions, s.id()) + ")");
                }
            }
        }
        assertEquals(List.of(), missing, "commands with a key that Quick Start does not list");
        for (String k : new String[]{"B", "W", "H", "P", "F2", "Ctrl+T", "Ctrl+S", "Ctrl+N"}) {
            assertTrue(text.contains(" " + k), "Quick Start names " + k);
        }
    }

    @Test
    void noTwoCommandsShareAKey() {
        Map<String, EditorAction> all = GuiDriver.get(() -> gui.window.actions());
        ActionRegistry actions = GuiDriver.get(() -> gui.window.actionRegistry());
        Map<KeyStroke, String> seen = new HashMap<>();
        List<String> clashes = new ArrayList<>();
        for (String id : all.keySet()) {
            ActionSpec s = actions.spec(id);
            List<KeyStroke> keys = new ArrayList<>(s.extraKeyStrokes());
            if (s.keyStroke() != null) {
                keys.add(s.keyStroke());
            }
            for (KeyStroke k : keys) {
                String other = seen.put(k, id);
                if (other != null) {
                    clashes.add(k + ": " + other + " and " + id);
                }
            }
        }
        assertEquals(List.of(), clashes);
        assertTrue(seen.size() > 40, "the table has its keys: " + seen.size());
    }

    @Test
    void theMenusShowEveryRowOfTheTable() {
        List<String> inMenus = GuiDriver.get(() -> {
            List<String> ids = new ArrayList<>();
            for (int i = 0; i < gui.window.getJMenuBar().getMenuCount(); i++) {
                JMenu m = gui.window.getJMenuBar().getMenu(i);
                for (int j = 0; j < m.getItemCount(); j++) {
                    JMenuItem item = m.getItem(j);
                    if (item != null && item.getAction() != null) {
                        ids.add((String) item.getAction().getValue("id"));
                    }
                }
            }
            return ids;
        });
        List<String> ids = new ArrayList<>(GuiDriver.get(() -> gui.window.actions()).keySet());
        assertEquals(ids.stream().sorted().toList(), inMenus.stream().sorted().toList());
        assertTrue(ids.stream().anyMatch(id -> id.startsWith(ActionTable.STORED_POSES + ".")), "the stored poses are in the Pose menu");
    }

    @Test
    void typedLettersNeverChooseASkinningMethod() {
        @SuppressWarnings("unchecked")
        JComboBox<SkinningMethod> method = (JComboBox<SkinningMethod>) GuiDriver.get(() -> EditorWindow.findByName(gui.window, "skin.method"));
        assertNotNull(method);
        assertFalse(GuiDriver.get(method::isFocusable), "the method list takes no keyboard focus");
        assertFalse(GuiDriver.get(() -> method.selectWithKeyChar('b')), "a typed b does not pick Binary");
        SkinningMethod before = GuiDriver.get(() -> gui.model().settings().method());
        boolean bones = GuiDriver.get(() -> gui.window.view().showBones());
        gui.focusView();
        gui.key(KeyEvent.VK_B);
        gui.waitFor("B toggles the bones", () -> gui.window.view().showBones() != bones, 3_000);
        assertEquals(before, GuiDriver.get(() -> gui.model().settings().method()));
        assertEquals(before, GuiDriver.get(method::getSelectedItem));
        gui.key(KeyEvent.VK_B);
        gui.waitFor("B toggles the bones back", () -> gui.window.view().showBones() == bones, 3_000);
    }
}
