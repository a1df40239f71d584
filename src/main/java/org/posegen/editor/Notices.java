package org.posegen.editor;

import org.posegen.skinning.SkinningMethod;

/**
 * The session's message for the user about the last change, kept until the editor takes it: set by
 * an operation, or by the rule that says when a change put painted weights out of use or back into
 * use. Confined to the editor's thread.
 */
final class Notices {
    private String notice;

    /** Leaves {@code n} as the notice. */
    void set(String n) {
        notice = n;
    }

    /** Leaves a notice when a change put painted weights out of use ({@code had} and not {@code has}), or back into use. */
    void paint(boolean had, boolean has, SkinningMethod method) {
        if (had && !has) {
            notice = "Painted weights replaced by a new " + method.id() + " bind; Undo restores them";
        } else if (!had && has) {
            notice = "Painted weights restored";
        }
    }

    /** The notice, then null until the next one. */
    String take() {
        String n = notice;
        notice = null;
        return n;
    }
}
