package org.posegen.parts;

import java.awt.image.BufferedImage;

/** The part map as a picture for inspection: one opaque colour per part, transparent elsewhere. */
public final class PartMapImage {
    /** Well separated colours for the first parts; rigs with more parts get spread colours of their own. */
    private static final int[] PALETTE = {
        0xE6194B, 0x3CB44B, 0xFFE119, 0x4363D8, 0xF58231, 0x911EB4, 0x42D4F4, 0xF032E6,
        0xBFEF45, 0xFABED4, 0x469990, 0xDCBEFF, 0x9A6324, 0x800000, 0xAAFFC3, 0x808000, 0x000075, 0xA9A9A9};

    private PartMapImage() {
    }

    /** The colour of part {@code p} (opaque ARGB). */
    public static int colour(int p) {
        if (p < PALETTE.length) {
            return 0xFF000000 | PALETTE[p];
        }
        // a bijection of the 24-bit numbers (an odd multiplier, then an xor-shift): distinct parts get distinct
        // colours, spread over the colour cube; one equal to a palette colour moves to the next
        for (int k = p; ; k += 1 << 15) {
            int x = (k * 0x9E3779) & 0xFFFFFF;
            x ^= x >>> 12;
            if (!inPalette(x)) {
                return 0xFF000000 | x;
            }
        }
    }

    private static boolean inPalette(int rgb) {
        for (int c : PALETTE) {
            if (c == rgb) {
                return true;
            }
        }
        return false;
    }

    /** How much of a part's colour a tinted pixel takes, 0..1. */
    public static final double TINT = 0.45;

    /**
     * A picture's pixels tinted by part, {@link #TINT} of each pixel's part colour over its own,
     * alpha kept, pixels in no part unchanged: the editor's "tinted parts" display.
     *
     * @param argb   straight ARGB pixels, row by row
     * @param labels the part of each pixel (or {@link PartMap#NONE}), or null to tint every pixel as {@code part}
     * @param part   the part when {@code labels} is null
     * @return a new array
     */
    public static int[] tint(int[] argb, short[] labels, int part) {
        int[] out = new int[argb.length];
        for (int i = 0; i < argb.length; i++) {
            int l = labels == null ? part : labels[i];
            int c = argb[i];
            if (l < 0 || (c >>> 24) == 0) {
                out[i] = c;
                continue;
            }
            int t = colour(l);
            int r = mix((c >> 16) & 0xFF, (t >> 16) & 0xFF), g = mix((c >> 8) & 0xFF, (t >> 8) & 0xFF), b = mix(c & 0xFF, t & 0xFF);
            out[i] = (c & 0xFF000000) | (r << 16) | (g << 8) | b;
        }
        return out;
    }

    private static int mix(int own, int tint) {
        return (int) Math.round(own + TINT * (tint - own));
    }

    /** A new TYPE_INT_ARGB picture of the map. */
    public static BufferedImage of(PartMap map) {
        int w = map.width(), h = map.height();
        int[] px = new int[w * h];
        short[] l = map.labels();
        for (int i = 0; i < px.length; i++) {
            px[i] = l[i] < 0 ? 0 : colour(l[i]);
        }
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        img.setRGB(0, 0, w, h, px, 0, w);
        return img;
    }
}
