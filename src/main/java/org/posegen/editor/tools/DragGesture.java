package org.posegen.editor.tools;

/**
 * Whether a press has become a drag: the pointer must first move more than
 * {@link Tool#DRAG_THRESHOLD} screen pixels from where it was pressed; from then on the gesture stays
 * a drag until the next press or {@link #reset}.
 */
final class DragGesture {
    private double pressX, pressY;
    private boolean moved;

    /** Starts a gesture at the pointer: not a drag yet. */
    void press(Pointer p) {
        pressX = p.x();
        pressY = p.y();
        moved = false;
    }

    /** Whether the gesture is a drag, now that the pointer is at {@code p}. */
    boolean track(Pointer p) {
        if (!moved && Tool.beyondThreshold(pressX, pressY, p)) {
            moved = true;
        }
        return moved;
    }

    /** Whether the gesture has become a drag. */
    boolean moved() {
        return moved;
    }

    /** Ends the gesture: no longer a drag. */
    void reset() {
        moved = false;
    }
}
