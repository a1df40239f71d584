package org.posegen.skinning;

import java.util.Locale;

/** How the deformer combines the motions of the bones that move one vertex. */
public enum BlendMode {
    /** Blend the positions each bone's motion gives the vertex (linear blend skinning; joints bent far shrink). */
    LINEAR,
    /**
     * Blend the bones' rotations and translations and move the vertex rigidly by the result (planar
     * dual quaternions), so a bent joint turns instead of collapsing.
     */
    RIGID;

    /** The lower-case name used on the command line and in files. */
    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Parses a command-line or file name, case-insensitively. */
    public static BlendMode parse(String s) {
        for (BlendMode m : values()) {
            if (m.id().equalsIgnoreCase(s.trim())) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown blend mode '" + s + "' (known: linear, rigid)");
    }
}
