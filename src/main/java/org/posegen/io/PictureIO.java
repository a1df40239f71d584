package org.posegen.io;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Iterator;

import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

/** Reads character pictures (PNG, JPEG, anything ImageIO reads) safely. */
public final class PictureIO {
    /** Largest side accepted, in pixels. */
    public static final int MAX_SIDE = 16384;
    /** Largest pixel count accepted (64 megapixels). */
    public static final long MAX_PIXELS = 64L << 20;

    private PictureIO() {
    }

    /**
     * Reads a picture as TYPE_INT_ARGB, upright as viewers show it (its EXIF orientation applied). The
     * size is checked from the header before any pixel is decoded, so a huge picture is refused
     * quickly; a PNG's chunk checksums are checked.
     *
     * @throws InputException for a missing, unreadable, corrupt, non-picture or too large file
     */
    public static BufferedImage read(Path file) {
        InputFiles.requireRegularFile(file, "picture");
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            if (in == null) {
                throw new InputException(file, "cannot be opened");
            }
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) {
                throw new InputException(file, "is not a picture Posegen can read (PNG, JPEG, GIF, BMP or TIFF expected)");
            }
            ImageReader reader = readers.next();
            try {
                String format = reader.getFormatName().toLowerCase(java.util.Locale.ROOT);
                boolean frames = format.equals("gif") || format.startsWith("tif"); // formats that hold several pictures
                reader.setInput(in, !frames, true);
                int w = reader.getWidth(0);
                int h = reader.getHeight(0);
                if (w <= 0 || h <= 0) {
                    throw new InputException(file, "has no pixels (" + w + "x" + h + ")");
                }
                if (w > MAX_SIDE || h > MAX_SIDE) { // a long thin strip may have few pixels: name the side
                    throw new InputException(file, "is too large: " + w + "x" + h + " pixels, " + Math.max(w, h)
                            + " on its longer side (at most " + MAX_SIDE + " per side and " + (MAX_PIXELS >> 20) + " megapixels)");
                }
                if ((long) w * h > MAX_PIXELS) {
                    throw new InputException(file, "is too large: " + w + "x" + h + " pixels, "
                            + Math.round((double) w * h / (1 << 20)) + " megapixels (at most "
                            + MAX_SIDE + " per side and " + (MAX_PIXELS >> 20) + " megapixels)");
                }
                byte[] pngExif = format.equals("png") ? PngChunks.check(file) : null;
                BufferedImage img = reader.read(0);
                if (img.getColorModel().getColorSpace().getType() == java.awt.color.ColorSpace.TYPE_CMYK) {
                    throw new InputException(file, "is a CMYK picture (printing colours), and Posegen reads RGB pictures: save it"
                            + " as an RGB PNG or JPEG");
                }
                int count = frames ? reader.getNumImages(true) : 1;
                if (count > 1) {
                    throw new InputException(file, "holds " + count + (format.equals("gif") ? " pictures (an animated GIF)"
                            : " pages (a multi-page TIFF)") + ", and Posegen poses one still picture: save the one you want as a PNG");
                }
                int orientation = PictureOrientation.of(file, format, pngExif);
                return PictureOrientation.upright(toArgb(img), orientation);
            } finally {
                reader.dispose();
            }
        } catch (InputException e) {
            throw e;
        } catch (OutOfMemoryError e) {
            throw OutOfMemory.reading(file, e);
        } catch (IOException | RuntimeException e) {
            OutOfMemoryError oom = OutOfMemory.inCauses(e);
            if (oom != null) {
                throw OutOfMemory.reading(file, oom); // ImageIO wraps it in an IIOException
            }
            String msg = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
            throw new InputException(file, "corrupt or truncated picture (" + msg + ")", e);
        }
    }

    /**
     * The picture as TYPE_INT_ARGB (the same object when it already is). A grey picture's values are
     * taken as they are (a PNG's grey is sRGB-encoded; Java's grey colour space is linear, and
     * converting through it would brighten every grey).
     */
    public static BufferedImage toArgb(BufferedImage img) {
        if (img.getType() == BufferedImage.TYPE_INT_ARGB) {
            return img;
        }
        if (img.getColorModel().getColorSpace().getType() == java.awt.color.ColorSpace.TYPE_GRAY
                && !(img.getColorModel() instanceof java.awt.image.IndexColorModel) && img.getRaster().getNumBands() <= 2) {
            return greyToArgb(img);
        }
        BufferedImage out = new BufferedImage(img.getWidth(), img.getHeight(), BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = out.createGraphics();
        g.drawImage(img, 0, 0, null);
        g.dispose();
        return out;
    }

    private static BufferedImage greyToArgb(BufferedImage img) {
        java.awt.image.Raster r = img.getRaster();
        int w = img.getWidth(), h = img.getHeight(), bands = r.getNumBands();
        int maxV = (1 << r.getSampleModel().getSampleSize(0)) - 1, maxA = bands > 1 ? (1 << r.getSampleModel().getSampleSize(1)) - 1 : 1;
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        int[] v = new int[w], a = new int[w], row = new int[w];
        for (int y = 0; y < h; y++) {
            r.getSamples(0, y, w, 1, 0, v);
            if (bands > 1) {
                r.getSamples(0, y, w, 1, 1, a);
            }
            for (int x = 0; x < w; x++) {
                int g = (int) ((v[x] * 255L + maxV / 2) / maxV), al = bands > 1 ? (int) ((a[x] * 255L + maxA / 2) / maxA) : 255;
                row[x] = al << 24 | g << 16 | g << 8 | g;
            }
            out.setRGB(0, y, w, 1, row, 0, w);
        }
        return out;
    }
}
