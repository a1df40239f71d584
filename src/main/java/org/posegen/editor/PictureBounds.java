package org.posegen.editor;

import java.awt.image.BufferedImage;

/** The opaque area of a picture, where a skeleton is placed on import. */
public final class PictureBounds {
    private PictureBounds() {
    }

    /**
     * The box around every pixel with alpha above 0: {minX, minY, maxX, maxY} in picture pixels,
     * max exclusive (a picture fully opaque gives {0, 0, width, height}), or null if the picture is
     * fully transparent.
     */
    public static double[] opaqueBox(BufferedImage picture) {
        int w = picture.getWidth(), h = picture.getHeight();
        int minX = w, minY = h, maxX = -1, maxY = -1;
        int[] row = new int[w];
        for (int y = 0; y < h; y++) {
            picture.getRGB(0, y, w, 1, row, 0, w);
            int first = -1, last = -1;
            for (int x = 0; x < w; x++) {
                if ((row[x] >>> 24) != 0) {
                    if (first < 0) {
                        first = x;
                    }
                    last = x;
                }
            }
            if (first >= 0) {
                minX = Math.min(minX, first);
                maxX = Math.max(maxX, last);
                minY = Math.min(minY, y);
                maxY = y;
            }
        }
        if (maxX < 0) {
            return null;
        }
        return new double[]{minX, minY, maxX + 1, maxY + 1};
    }
}
