package org.posegen.editor.ui;

import java.util.ArrayList;
import java.util.List;

import javax.swing.KeyStroke;

/**
 * Help ▸ Quick Start, written from the {@link ActionTable}: the workflow in five steps naming each
 * command with its key as the table gives it, then every command that has a key, menu by menu. A
 * key changed in the table changes here, and a command the steps name that is gone fails loudly
 * instead of leaving a wrong hint.
 */
final class QuickStart {
    private QuickStart() {
    }

    /** The text. */
    static String text(ActionRegistry actions) {
        List<String> l = new ArrayList<>();
        l.add("1. " + menuItem(actions, "File", "file.import") + ", or drop a PNG onto the window.");
        l.add("   The biped skeleton is fitted to the character (red joints: check them).");
        l.add("2. Fit it: with " + named(actions, "tool.move") + ", drag the yellow control points onto the");
        l.add("   joints; drag a bone's middle to move it with its children.");
        l.add("3. The picture is bound to the bones by itself after every drag (\"Binding…\");");
        l.add("   " + named(actions, "skin.auto") + " binds again with another method, sigma or blending.");
        l.add("4. Pose: click a pose button (wave, walk, ...; Ctrl+1 to Ctrl+9 load the");
        l.add("   first nine), or with the rotate tools (" + keys(actions, "tool.rotateCcw") + ", "
                + keys(actions, "tool.rotateCw") + ") click a bone to turn it one");
        l.add("   step, drag it to turn it freely. " + keys(actions, "pose.ccw1") + " / " + keys(actions, "pose.cw1")
                + " turn the");
        l.add("   selected bone 1° (" + keys(actions, "pose.ccw10") + ": 10°). " + named(actions, "pose.angle") + ".");
        l.add("5. " + menuItem(actions, "File", "file.exportPng") + ", or " + named(actions, "file.exportAnimation") + ".");
        l.add("");
        l.add("Wheel: zoom. Middle button (or " + named(actions, "tool.camera") + "): pan.");
        l.add("Timeline ruler: Ctrl+wheel zooms, the wheel scrolls.");
        l.add("");
        l.add("Keys");
        for (ActionTable.MenuSpec m : actions.menus()) {
            List<String> items = new ArrayList<>();
            for (ActionSpec s : m.rows()) {
                if (s.isAction() && s.key() != null) {
                    items.add(clean(s.name()) + " " + keys(actions, s.id()));
                }
            }
            if (!items.isEmpty()) {
                l.add(m.title() + ": " + String.join(" · ", items));
            }
        }
        return String.join("\n", l);
    }

    /** "File > Import Picture (Ctrl+I)". */
    private static String menuItem(ActionRegistry actions, String menu, String id) {
        return menu + " > " + named(actions, id);
    }

    /** "Import Picture (Ctrl+I)". */
    private static String named(ActionRegistry actions, String id) {
        String k = keys(actions, id);
        return clean(actions.spec(id).name()) + (k.isEmpty() ? "" : " (" + k + ")");
    }

    /** "Ctrl+Y or Ctrl+Shift+Z": the accelerator and the further keys. */
    static String keys(ActionRegistry actions, String id) {
        ActionSpec s = actions.spec(id);
        List<String> r = new ArrayList<>();
        if (s.keyStroke() != null) {
            r.add(EditorAction.describe(s.keyStroke()));
        }
        for (KeyStroke ks : s.extraKeyStrokes()) {
            r.add(EditorAction.describe(ks));
        }
        return String.join(" or ", r);
    }

    private static String clean(String name) {
        return name.replace("…", "");
    }
}
