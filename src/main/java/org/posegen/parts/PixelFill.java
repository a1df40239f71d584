package org.posegen.parts;

/**
 * A way to fill the pixels a part hides under the parts in front of it from the part's own pixels
 * ({@link PatchFill} in use, {@link NearestFill} its start and the one it is measured against).
 */
@FunctionalInterface
interface PixelFill {
    /**
     * Fills {@code rgb} (0xRRGGBB per pixel of a {@code w x h} box, row by row) where {@code known}
     * is false, for the pixels where {@code wanted} is true, from the known pixels; {@code seen} are
     * the part's pixels whose colours {@code rgb} holds (the known ones and its drawn lines, which may
     * be looked at but not copied). Known and unwanted pixels are left as they are; with no known pixel
     * nothing changes. Runs on the calling thread.
     */
    void fill(int[] rgb, boolean[] seen, boolean[] known, boolean[] wanted, int w, int h);
}
