package org.posegen.export;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.Comparator;

import org.posegen.math.Bounds;
import org.posegen.mesh.CanvasMesh;
import org.posegen.parts.PartedCharacter;

/**
 * The exports' texture when parts are on: one page holding every part's own texture (its pixels
 * and its filled hidden pixels), each cropped to the box of its mesh's vertices plus one pixel and
 * bled as {@link ExportTexture#bled}, packed on shelves (tallest first) with {@value #GAP} transparent
 * pixels between them, so no part samples another's pixels. A picture point (x, y) of part p lies at
 * ({@code x + offsetX(p)}, {@code y + offsetY(p)}) on the page, in pixels (y down). Immutable.
 */
final class PartAtlas {
    /** Transparent pixels between two regions. */
    static final int GAP = 2;

    private final BufferedImage page;
    private final int[] offsetX;
    private final int[] offsetY;

    private PartAtlas(BufferedImage page, int[] offsetX, int[] offsetY) {
        this.page = page;
        this.offsetX = offsetX;
        this.offsetY = offsetY;
    }

    /** The atlas of a parted character's parts (parts with no triangle get no region). */
    static PartAtlas of(PartedCharacter pc) {
        int n = pc.partCount();
        int w = pc.map().width(), h = pc.map().height();
        int[][] box = new int[n][];
        long area = 0;
        int widest = 1;
        for (int p = 0; p < n; p++) {
            CanvasMesh m = pc.mesh(p);
            if (m.triangleCount() == 0) {
                continue;
            }
            double[] r = Bounds.of(m.restPositions());
            double x0 = r[0], y0 = r[1], x1 = r[2], y1 = r[3];
            int bx0 = Math.max(0, (int) Math.floor(x0) - 1), by0 = Math.max(0, (int) Math.floor(y0) - 1);
            int bx1 = Math.min(w, (int) Math.ceil(x1) + 1), by1 = Math.min(h, (int) Math.ceil(y1) + 1);
            box[p] = new int[]{bx0, by0, bx1 - bx0, by1 - by0};
            area += (long) (box[p][2] + GAP) * (box[p][3] + GAP);
            widest = Math.max(widest, box[p][2] + GAP);
        }
        int pageWidth = Math.max(widest, (int) Math.ceil(Math.sqrt(area * 1.15)));
        Integer[] byHeight = new Integer[n];
        for (int p = 0; p < n; p++) {
            byHeight[p] = p;
        }
        Arrays.sort(byHeight, Comparator.comparingInt((Integer p) -> box[p] == null ? 0 : -box[p][3]).thenComparingInt(p -> p));
        int[] ox = new int[n], oy = new int[n];
        int x = 0, y = 0, shelf = 0, pageHeight = 1;
        for (int p : byHeight) {
            if (box[p] == null) {
                continue;
            }
            if (x + box[p][2] > pageWidth) {
                x = 0;
                y += shelf + GAP;
                shelf = 0;
            }
            ox[p] = x - box[p][0];
            oy[p] = y - box[p][1];
            x += box[p][2] + GAP;
            shelf = Math.max(shelf, box[p][3]);
            pageHeight = Math.max(pageHeight, y + box[p][3]);
        }
        int pw = 1;
        for (int p = 0; p < n; p++) {
            if (box[p] != null) {
                pw = Math.max(pw, ox[p] + box[p][0] + box[p][2]);
            }
        }
        BufferedImage page = new BufferedImage(pw, pageHeight, BufferedImage.TYPE_INT_ARGB);
        for (int p = 0; p < n; p++) {
            if (box[p] == null) {
                continue;
            }
            int[] b = box[p];
            BufferedImage crop = pc.texture(p).getSubimage(b[0] - pc.textureX(p), b[1] - pc.textureY(p), b[2], b[3]);
            BufferedImage bled = ExportTexture.bled(crop);
            page.setRGB(ox[p] + b[0], oy[p] + b[1], b[2], b[3], bled.getRGB(0, 0, b[2], b[3], null, 0, b[2]), 0, b[2]);
        }
        return new PartAtlas(page, ox, oy);
    }

    /** The page, TYPE_INT_ARGB, straight alpha. */
    BufferedImage page() {
        return page;
    }

    /** Page x minus picture x for part p. */
    int offsetX(int p) {
        return offsetX[p];
    }

    /** Page y minus picture y for part p. */
    int offsetY(int p) {
        return offsetY[p];
    }
}
