package org.posegen.editor;

/**
 * What an exported picture shows.
 *
 * @param scale     output pixels per picture pixel, in (0, 16]
 * @param bones     draw the bones over the character
 * @param wireframe draw the mesh wireframe over the character
 */
public record ExportOptions(double scale, boolean bones, boolean wireframe) {
    public static final double MAX_SCALE = 16;

    public ExportOptions {
        if (!(scale > 0) || scale > MAX_SCALE) {
            throw new IllegalArgumentException("scale must be in (0, " + MAX_SCALE + "], got " + scale);
        }
    }

    public static ExportOptions plain() {
        return new ExportOptions(1, false, false);
    }
}
