package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.util.Arrays;

import org.posegen.io.PictureIO;
import org.posegen.parts.PartMapImage;

/**
 * The rest picture tinted by part ({@link PartMapImage#tint}), the lines between two parts drawn
 * white, for the part tools. Kept up to date by rows: after a brush dab or a cut only the rows whose
 * labels changed (and their neighbours, for the lines) are tinted again, in place, so a stroke on a
 * 2048 x 2048 picture does not tint four million pixels per dab. {@link #version()} grows with every
 * change of the image's pixels (the view uploads it again). Confined to the editor's thread.
 */
final class TintedPicture {
    private BufferedImage source;
    private int[] pixels; // the source's, straight ARGB row by row
    private BufferedImage image;
    private int[] out; // the image's own pixels
    private short[] shown; // the labels the image shows (a copy)
    private int version;

    /** Grows whenever the image's pixels changed. */
    int version() {
        return version;
    }

    /**
     * The picture tinted by {@code labels} (one per pixel), made or brought up to date; the same
     * image object while the picture is the same.
     */
    BufferedImage of(BufferedImage picture, short[] labels) {
        int w = picture.getWidth(), h = picture.getHeight();
        if (picture != source || shown == null || shown.length != labels.length) {
            source = picture;
            pixels = PictureIO.toArgb(picture).getRGB(0, 0, w, h, null, 0, w);
            image = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
            out = ((DataBufferInt) image.getRaster().getDataBuffer()).getData();
            shown = labels.clone();
            retint(w, h, 0, h - 1);
            return image;
        }
        int first = -1, last = -1;
        for (int y = 0; y < h; y++) {
            if (!Arrays.equals(labels, y * w, (y + 1) * w, shown, y * w, (y + 1) * w)) {
                first = first < 0 ? y : first;
                last = y;
            }
        }
        if (first >= 0) {
            System.arraycopy(labels, first * w, shown, first * w, (last - first + 1) * w);
            retint(w, h, Math.max(0, first - 1), Math.min(h - 1, last + 1));
        }
        return image;
    }

    /** Tints rows {@code y0..y1} of the image from the source and {@link #shown}, lines included. */
    private void retint(int w, int h, int y0, int y1) {
        int from = y0 * w, to = (y1 + 1) * w;
        int[] t = PartMapImage.tint(Arrays.copyOfRange(pixels, from, to), Arrays.copyOfRange(shown, from, to), 0);
        System.arraycopy(t, 0, out, from, t.length);
        for (int y = y0; y <= y1; y++) {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                short l = shown[i];
                boolean edge = l >= 0 && (x + 1 < w && shown[i + 1] >= 0 && shown[i + 1] != l
                        || y + 1 < h && shown[i + w] >= 0 && shown[i + w] != l);
                if (edge) {
                    out[i] |= 0x00FFFFFF; // white where two parts meet, alpha kept
                }
            }
        }
        version++;
    }
}
