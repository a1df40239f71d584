package org.posegen.io;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

import com.drew.imaging.ImageProcessingException;
import com.drew.imaging.jpeg.JpegMetadataReader;
import com.drew.imaging.tiff.TiffMetadataReader;
import com.drew.lang.ByteArrayReader;
import com.drew.metadata.Metadata;
import com.drew.metadata.MetadataException;
import com.drew.metadata.exif.ExifIFD0Directory;
import com.drew.metadata.exif.ExifReader;

/**
 * A picture's EXIF orientation (TIFF tag 274: in a JPEG's APP1 segment, a PNG's {@code eXIf} chunk,
 * a TIFF's first directory): how the stored pixels are turned or mirrored from the picture a viewer
 * shows, so a photo or scan stored sideways is read upright as every viewer shows it. Values 1-8 as
 * the EXIF standard numbers them (1 as stored, 3 turned half round, 6 and 8 stored a quarter turn off,
 * 2/4/5/7 mirrored). GIF and BMP carry none. Stateless.
 */
final class PictureOrientation {
    private PictureOrientation() {
    }

    /**
     * The orientation of a picture, 1 when it has none or none that is readable.
     *
     * @param format   the reader's format name, lower case
     * @param pngExif  a PNG's EXIF block ({@link PngChunks#check}), or null
     */
    static int of(Path file, String format, byte[] pngExif) {
        try {
            Metadata m;
            if (format.equals("png")) {
                if (pngExif == null) {
                    return 1;
                }
                m = new Metadata();
                new ExifReader().extract(new ByteArrayReader(pngExif), m);
            } else if (format.equals("jpeg") || format.equals("jpg")) {
                m = JpegMetadataReader.readMetadata(file.toFile(), List.of(new ExifReader())); // APP1 only, up to the pixels
            } else if (format.startsWith("tif")) {
                m = TiffMetadataReader.readMetadata(file.toFile());
            } else {
                return 1;
            }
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

    /** {@code img} (TYPE_INT_ARGB) as a viewer shows it under {@code orientation}; the same object for 1. */
    static BufferedImage upright(BufferedImage img, int orientation) {
        if (orientation <= 1 || orientation > 8) {
            return img;
        }
        int w = img.getWidth(), h = img.getHeight();
        boolean swap = orientation >= 5;
        int ow = swap ? h : w, oh = swap ? w : h;
        BufferedImage out = new BufferedImage(ow, oh, BufferedImage.TYPE_INT_ARGB);
        int[] src = ((DataBufferInt) img.getRaster().getDataBuffer()).getData();
        int[] dst = ((DataBufferInt) out.getRaster().getDataBuffer()).getData();
        for (int y = 0, o = 0; y < oh; y++) {
            // the stored pixel shown at (0, y), and the step to the one shown at (x + 1, y)
            int i, step;
            switch (orientation) {
                case 2 -> { i = y * w + w - 1; step = -1; }
                case 3 -> { i = (h - 1 - y) * w + w - 1; step = -1; }
                case 4 -> { i = (h - 1 - y) * w; step = 1; }
                case 5 -> { i = y; step = w; }
                case 6 -> { i = (h - 1) * w + y; step = -w; }
                case 7 -> { i = (h - 1) * w + w - 1 - y; step = -w; }
                default -> { i = w - 1 - y; step = w; } // 8
            }
            for (int x = 0; x < ow; x++, i += step) {
                dst[o++] = src[i];
            }
        }
        return out;
    }
}
