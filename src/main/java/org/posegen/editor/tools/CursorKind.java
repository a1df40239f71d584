package org.posegen.editor.tools;

/** Which mouse cursor the view should show; the Swing side maps these to cursors. */
public enum CursorKind {
    DEFAULT,
    /** Over something the tool can act on. */
    HAND,
    /** Panning. */
    PAN,
    /** Moving a joint or bone. */
    MOVE,
    /** Turning a bone. */
    ROTATE,
    /** Waiting for the binding. */
    WAIT
}
