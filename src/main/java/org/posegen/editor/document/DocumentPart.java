package org.posegen.editor.document;

/** A part of a {@link Document} that a change touched; listeners get the set of them in one call. */
public enum DocumentPart {
    /** A new picture or canvas mesh (a picture imported, or the cell size or trimming changed). */
    PICTURE,
    /** The rest skeleton: bones moved, added, removed, renamed, or another rig. */
    RIG,
    /** The skinning settings. */
    SETTINGS,
    /** The pose. */
    POSE,
    /** The painted weight maps. */
    WEIGHTS,
    /** The clip on the timeline. */
    TIMELINE,
    /** The body parts: on or off, or a part map edited by hand. */
    PARTS
}
