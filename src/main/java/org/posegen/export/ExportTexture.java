package org.posegen.export;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;

import javax.imageio.ImageIO;

/**
 * The picture as the exports' texture (glTF image, Spine atlas page, DragonBones texture): a PNG with
 * the picture's own alpha, whose fully transparent pixels near the character take the colour of their
 * opaque neighbours (with parts, each part's region of the {@link PartAtlas} is bled the same way). Engines filter straight-alpha textures, so a transparent black border would
 * darken every anti-aliased edge; Posegen's own renderer avoids that with premultiplied alpha.
 */
public final class ExportTexture {
    /** How many pixels the colours are grown into the transparent area. */
    static final int BLEED = 4;

    private ExportTexture() {
    }

    /** The texture PNG of an export mesh: the picture bled, or the parts' atlas (already bled). */
    static byte[] png(ExportMesh mesh) {
        return png(mesh.parted() ? mesh.texture() : bled(mesh.texture()));
    }

    private static byte[] png(BufferedImage texture) {
        try {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            if (!ImageIO.write(texture, "png", out)) {
                throw new IllegalStateException("no PNG writer available");
            }
            return out.toByteArray();
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    /** A copy of {@code picture} (alpha unchanged) with colour grown {@value #BLEED} px into its fully transparent pixels. */
    public static BufferedImage bled(BufferedImage picture) {
        int w = picture.getWidth(), h = picture.getHeight();
        int[] px = picture.getRGB(0, 0, w, h, null, 0, w);
        boolean[] filled = new boolean[w * h];
        for (int i = 0; i < px.length; i++) {
            filled[i] = (px[i] >>> 24) != 0;
        }
        int[] next = px.clone();
        for (int pass = 0; pass < BLEED; pass++) {
            boolean[] now = filled.clone();
            boolean grew = false;
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int i = y * w + x;
                    if (filled[i]) {
                        continue;
                    }
                    int r = 0, g = 0, b = 0, n = 0;
                    for (int dy = -1; dy <= 1; dy++) {
                        for (int dx = -1; dx <= 1; dx++) {
                            int xx = x + dx, yy = y + dy;
                            if ((dx | dy) != 0 && xx >= 0 && yy >= 0 && xx < w && yy < h && filled[yy * w + xx]) {
                                int p = px[yy * w + xx];
                                r += (p >> 16) & 0xFF;
                                g += (p >> 8) & 0xFF;
                                b += p & 0xFF;
                                n++;
                            }
                        }
                    }
                    if (n > 0) {
                        next[i] = (px[i] & 0xFF000000) | ((r / n) << 16) | ((g / n) << 8) | (b / n);
                        now[i] = true;
                        grew = true;
                    }
                }
            }
            System.arraycopy(next, 0, px, 0, px.length);
            filled = now;
            if (!grew) {
                break;
            }
        }
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        out.setRGB(0, 0, w, h, px, 0, w);
        return out;
    }
}
