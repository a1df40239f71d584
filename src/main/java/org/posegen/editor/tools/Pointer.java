package org.posegen.editor.tools;

/**
 * A pointer position in screen pixels of the view (origin top-left, y down) with the modifier keys
 * held.
 */
public record Pointer(double x, double y, boolean shift, boolean control, boolean alt) {
    public static Pointer at(double x, double y) {
        return new Pointer(x, y, false, false, false);
    }
}
