package org.posegen.editor;

/** What changed in an {@link EditorSession}; listeners get the set of them once per operation. */
public enum Change {
    /** A new picture and canvas mesh (the GL view re-uploads texture and mesh). */
    PICTURE,
    /** The rest skeleton changed: bones moved, added, removed or renamed, or another rig loaded. */
    RIG,
    /** What is drawn moved: bone segments, control points or deformed mesh positions. */
    POSE,
    /** Binding (skinning) started or finished. */
    BINDING,
    /** Cutting the body parts in the background started or finished (see {@link BodyParts#cutting()}). */
    PARTS,
    /** The weight map in use changed (a new binding, or painting). */
    WEIGHTS,
    /** The skinning settings (method, sigma) changed. */
    SETTINGS,
    /** The selected bone changed. */
    SELECTION,
    /** Fit or pose mode changed. */
    MODE,
    /** The clip on the timeline changed (keys, ease, rate, loop), or the playhead moved. */
    TIMELINE,
    /** The project file, the dirty flag or the undo history changed (title, undo/redo menu items). */
    DOCUMENT
}
