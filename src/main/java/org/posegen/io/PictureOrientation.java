package org.posegen.io;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;

import com.drew.imaging.ImageMetadataReader;
import com.drew.imaging.ImageProcessingException;
import com.drew.metadata.Metadata;
import com.drew.metadata.MetadataException;
import com.drew.metadata.exif.ExifIFD0Directory;

/**
 * A picture's EXIF orientation (TIFF tag 274, in JPEG, PNG {@code eXIf} and TIFF files): how the
 * stored pixels are turned or mirrored from the picture a viewer shows, so a photo or scan stored
 * sideways is read upright as every viewer shows it. Values 1-8 as the EXIF standard numbers them
 * (1 as stored, 3 turned half round, 6 and 8 stored a quarter turn off, 2/4/5/7 mirrored). Stateless.
 */
final class PictureOrientation {
    private PictureOrientation() {
    }

    /** The orientation stored in {@code file}, 1 when it has none or none that is readable. */
    static int of(Path file) {
        try {
            Metadata m = ImageMetadataReader.readMetadata(file.toFile());
            for (ExifIFD0Directory d : m.getDirectoriesOfType(ExifIFD0Directory.class)) {
                if (d.containsTag(ExifIFD0Directory.TAG_ORIENTATION)) {
                    int o = d.getInt(ExifIFD0Directory.TAG_ORIENTATION);
                    return o >= 1 && o <= 8 ? o : 1;
                }
            }
        } catch (ImageProcessingException | MetadataException | IOException | RuntimeException e) {
            // metadata that cannot be read: the pixels are shown as stored, as viewers do
        }
        return 1;
    }

    /** Whether {@code orientation} swaps width and height. */
    static boolean swapsSides(int orientation) {
        return orientation >= 5;
    }

    /** {@code img} (TYPE_INT_ARGB) as a viewer shows it under {@code orientation}; the same object for 1. */
    static BufferedImage upright(BufferedImage img, int orientation) {
        if (orientation <= 1 || orientation > 8) {
            return img;
        }
        int w = img.getWidth(), h = img.getHeight();
        boolean swap = swapsSides(orientation);
        int ow = swap ? h : w, oh = swap ? w : h;
        int[] src = img.getRGB(0, 0, w, h, null, 0, w);
        int[] dst = new int[src.length];
        for (int y = 0; y < oh; y++) {
            for (int x = 0; x < ow; x++) {
                int sx, sy; // the stored pixel shown at (x, y)
                switch (orientation) {
                    case 2 -> { sx = w - 1 - x; sy = y; }
                    case 3 -> { sx = w - 1 - x; sy = h - 1 - y; }
                    case 4 -> { sx = x; sy = h - 1 - y; }
                    case 5 -> { sx = y; sy = x; }
                    case 6 -> { sx = y; sy = h - 1 - x; }
                    case 7 -> { sx = w - 1 - y; sy = h - 1 - x; }
                    default -> { sx = w - 1 - y; sy = x; } // 8
                }
                dst[y * ow + x] = src[sy * w + sx];
            }
        }
        BufferedImage out = new BufferedImage(ow, oh, BufferedImage.TYPE_INT_ARGB);
        out.setRGB(0, 0, ow, oh, dst, 0, ow);
        return out;
    }
}
