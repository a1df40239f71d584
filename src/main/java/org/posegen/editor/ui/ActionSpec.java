package org.posegen.editor.ui;

import java.util.ArrayList;
import java.util.List;

import javax.swing.KeyStroke;

/**
 * One row of the editor's action table ({@link ActionTable}): what a menu item, a toolbar button and
 * a key binding share. Keys are written as {@link KeyStroke#getKeyStroke(String)} reads them
 * ({@code "ctrl shift S"}, {@code "F2"}, {@code "B"}); a row may have further keys that do the same
 * ({@link #alsoKeys}). A toggle row's state shows in check boxes and toggle buttons; radio rows of one
 * group show as radio items of which one is selected.
 *
 * @param id        stable id ("file.import"); tests and the toolbars find actions by it
 * @param name      menu text
 * @param key       the accelerator shown in the menu, or null
 * @param icon      toolbar icon, or null
 * @param tip       tooltip (the key is appended), or null for the name
 * @param kind      plain, toggle or radio
 * @param group     the radio group, or null
 * @param selected  a toggle's initial state
 * @param extraKeys further keys bound to the action (not shown in the menu)
 * @param body      what it does
 */
record ActionSpec(String id, String name, String key, Icons.Kind icon, String tip, Kind kind, String group,
                  boolean selected, List<String> extraKeys, EditorAction.Body body) {
    /** How a row shows in menus. */
    enum Kind {
        PLAIN, TOGGLE, RADIO, SEPARATOR, PLACEHOLDER
    }

    /** A menu separator. */
    static final ActionSpec SEPARATOR = new ActionSpec("-", "", null, null, null, Kind.SEPARATOR, null, false, List.of(), () -> { });

    ActionSpec {
        extraKeys = List.copyOf(extraKeys);
        for (String k : keys(key, extraKeys)) {
            if (KeyStroke.getKeyStroke(k) == null) {
                throw new IllegalArgumentException("action " + id + ": bad key '" + k + "'");
            }
        }
    }

    /** A plain command. */
    static ActionSpec of(String id, String name, String key, Icons.Kind icon, String tip, EditorAction.Body body) {
        return new ActionSpec(id, name, key, icon, tip, Kind.PLAIN, null, false, List.of(), body);
    }

    /**
     * Where rows made at run time go (the stored poses in the Pose menu); {@code id} names the kind.
     */
    static ActionSpec placeholder(String id) {
        return new ActionSpec(id, "", null, null, null, Kind.PLACEHOLDER, null, false, List.of(), () -> { });
    }

    /** The same row as a toggle starting in {@code state}. */
    ActionSpec toggle(boolean state) {
        return new ActionSpec(id, name, key, icon, tip, Kind.TOGGLE, group, state, extraKeys, body);
    }

    /** The same row as a radio item of {@code radioGroup}. */
    ActionSpec radio(String radioGroup) {
        return new ActionSpec(id, name, key, icon, tip, Kind.RADIO, radioGroup, false, extraKeys, body);
    }

    /** The same row with further keys that do the same. */
    ActionSpec alsoKeys(String... keys) {
        List<String> all = new ArrayList<>(extraKeys);
        all.addAll(List.of(keys));
        return new ActionSpec(id, name, key, icon, tip, kind, group, selected, all, body);
    }

    /** The accelerator, or null. */
    KeyStroke keyStroke() {
        return key == null ? null : KeyStroke.getKeyStroke(key);
    }

    /** The further keys. */
    List<KeyStroke> extraKeyStrokes() {
        return extraKeys.stream().map(KeyStroke::getKeyStroke).toList();
    }

    /** Whether this row is a command (not a separator or a placeholder). */
    boolean isAction() {
        return kind != Kind.SEPARATOR && kind != Kind.PLACEHOLDER;
    }

    private static List<String> keys(String key, List<String> extra) {
        List<String> r = new ArrayList<>(extra);
        if (key != null) {
            r.add(key);
        }
        return r;
    }
}
