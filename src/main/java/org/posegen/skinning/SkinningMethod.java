package org.posegen.skinning;

import java.util.Locale;

/** How vertices are bound to bones. */
public enum SkinningMethod {
    /** Each vertex fully bound to its nearest bone (thesis variant A). */
    BINARY,
    /** Gaussian of the straight-line distance to each bone, normalised per vertex (thesis variant B). */
    GAUSSIAN,
    /** Gaussian of the distance measured inside the picture's opaque area, so separated parts do not pull each other. */
    CONTOUR;

    /** The lower-case name used on the command line and in files. */
    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Parses a command-line or file name, case-insensitively. */
    public static SkinningMethod parse(String s) {
        for (SkinningMethod m : values()) {
            if (m.id().equalsIgnoreCase(s.trim())) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown skinning method '" + s + "' (known: binary, gaussian, contour)");
    }
}
