package org.posegen.parts;

import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

import javax.imageio.ImageIO;

import org.posegen.io.PictureIO;
import org.posegen.skeleton.fit.Biped;

/**
 * The true part maps of the real drawings ({@code src/test/resources/parts/NAME-truth.png}, one
 * {@link PartMapImage#colour colour} per part of the biped, transparent where the drawing is), drawn
 * by hand as polygons placed on zoomed crops of each drawing: the torso is every opaque pixel no
 * polygon covers; then, each over the ones before, the legs, the head, the upper arms and the forearms
 * with hands. Only the side of a polygon that meets another part is placed with care (within about a
 * pixel of the drawn line: a sleeve's seam, the hem of a short sleeve, a hand's outline, the collar);
 * its other sides run out into the background. Where no line is drawn the cut is a straight line
 * a person would choose: a sleeve of the shirt's colour from the armpit up to the top of the
 * shoulder, the upper leg at the hip joints' height (trousers) or the skirt's top, the split between
 * the legs at the fold between them, the knees straight across. {@link #main} writes the files;
 * {@link #labels} reads one back as part labels.
 */
final class RealDrawingTruth {
    /** Per drawing, per part (by its first bone) the polygons, x y pairs in the drawing's own pixels. */
    static final Map<String, Map<String, double[][]>> POLYGONS = Map.of(
        "doctor.png", parts(
            "upper_leg_l", new double[][]{{40, 452, 137, 452, 137, 590, 40, 590}},
            "upper_leg_r", new double[][]{{137, 452, 242, 452, 242, 590, 137, 590}},
            "lower_leg_l", new double[][]{{0, 590, 138, 590, 138, 700, 0, 700}},
            "lower_leg_r", new double[][]{{138, 590, 242, 590, 242, 700, 138, 700}},
            "neck", new double[][]{{0, 0, 242, 0, 242, 146, 150, 139, 118, 173, 104, 153, 0, 150}},
            "upper_arm_l", new double[][]{{90, 150, 96, 188, 78, 220, 76, 260, 79, 296, 0, 282, 0, 150}},
            "upper_arm_r", new double[][]{{192, 162, 184, 203, 187, 250, 188, 281, 240, 302, 250, 302, 250, 150, 195, 150}},
            "lower_arm_l", new double[][]{{79, 296, 80, 300, 82, 333, 65, 375, 58, 380, 58, 420, 0, 420, 0, 282}},
            "lower_arm_r", new double[][]{{250, 302, 240, 302, 188, 281, 143, 317, 125, 313, 105, 313, 92, 315, 84, 321, 82, 330,
                85, 342, 92, 348, 100, 349, 115, 346, 135, 339, 155, 339, 162, 342, 170, 355, 174, 366, 200, 345, 250, 305}}),
        "police.png", parts(
            "upper_leg_l", new double[][]{{40, 370, 150, 370, 150, 450, 149, 520, 40, 520}},
            "upper_leg_r", new double[][]{{150, 370, 241, 370, 241, 520, 149, 520, 150, 450}},
            "lower_leg_l", new double[][]{{0, 520, 149, 520, 152, 640, 150, 700, 0, 700}},
            "lower_leg_r", new double[][]{{149, 520, 241, 520, 241, 700, 150, 700, 152, 640}},
            "neck", new double[][]{{0, 0, 241, 0, 241, 150, 152, 158, 138, 192, 106, 158, 0, 160}},
            "upper_arm_l", new double[][]{{72, 165, 72, 178, 77, 244, 58, 266, 50, 259, 26, 266, 0, 270, 0, 165}},
            "upper_arm_r", new double[][]{{193, 165, 193, 178, 192, 247, 215, 269, 231, 262, 236, 250, 260, 250, 260, 165}},
            "lower_arm_l", new double[][]{{0, 270, 26, 266, 50, 259, 58, 266, 50, 280, 58, 305, 68, 318, 80, 324, 92, 327, 104, 330,
                108, 338, 106, 352, 95, 357, 78, 358, 50, 345, 0, 300}},
            "lower_arm_r", new double[][]{{192, 248, 215, 270, 231, 262, 236, 250, 250, 250, 250, 390, 205, 378, 195, 376, 187, 370,
                182, 360, 182, 350, 188, 340, 195, 330, 200, 323, 205, 316, 205, 268}}));

    /** Painting order: each over the ones before (the torso is what no polygon covers). */
    static final String[] ORDER = {"upper_leg_l", "upper_leg_r", "lower_leg_l", "lower_leg_r", "neck",
        "upper_arm_l", "upper_arm_r", "lower_arm_l", "lower_arm_r"};

    private RealDrawingTruth() {
    }

    private static Map<String, double[][]> parts(Object... pairs) {
        Map<String, double[][]> m = new LinkedHashMap<>();
        for (int i = 0; i < pairs.length; i += 2) {
            m.put((String) pairs[i], (double[][]) pairs[i + 1]);
        }
        return m;
    }

    /** The true map of a drawing as a picture of its own size, painted from {@link #POLYGONS}. */
    static BufferedImage paint(String file, BufferedImage drawing) {
        PartGroups groups = PartGroups.of(Biped.rig(RealDrawings.joints(file)));
        int w = drawing.getWidth(), h = drawing.getHeight();
        BufferedImage parts = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = parts.createGraphics(); // no anti-aliasing: one part per pixel
        g.setColor(new java.awt.Color(PartMapImage.colour(0)));
        g.fillRect(0, 0, w, h);
        Map<String, double[][]> polygons = POLYGONS.get(file);
        for (String first : ORDER) {
            g.setColor(new java.awt.Color(PartMapImage.colour(groups.partOf(groups.rig().indexOf(first)))));
            for (double[] poly : polygons.get(first)) {
                Path2D.Double path = new Path2D.Double();
                path.moveTo(poly[0], poly[1]);
                for (int k = 2; k < poly.length; k += 2) {
                    path.lineTo(poly[k], poly[k + 1]);
                }
                path.closePath();
                g.fill(path);
            }
        }
        g.dispose();
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                out.setRGB(x, y, (drawing.getRGB(x, y) >>> 24) == 0 ? 0 : parts.getRGB(x, y));
            }
        }
        return out;
    }

    /**
     * The true labels of a drawing's case, over its picture with the margin {@link RealDrawings#character} adds.
     *
     * @throws IllegalStateException when the truth file names a colour that is no part, or marks a
     *                               transparent pixel or leaves an opaque one out
     */
    static short[] labels(RealDrawings.Case k, BufferedImage padded, PartGroups groups) {
        BufferedImage truth = PictureIO.read(resource(k.file().replace(".png", "-truth.png")));
        int w = padded.getWidth(), h = padded.getHeight(), m = RealDrawings.MARGIN;
        Map<Integer, Short> part = new java.util.HashMap<>();
        for (int p = 0; p < groups.partCount(); p++) {
            part.put(PartMapImage.colour(p), (short) p);
        }
        short[] out = new short[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int tx = x - m, ty = y - m;
                int c = tx >= 0 && ty >= 0 && tx < truth.getWidth() && ty < truth.getHeight() ? truth.getRGB(tx, ty) : 0;
                boolean opaque = (padded.getRGB(x, y) >>> 24) > 0;
                if ((c >>> 24) == 0) {
                    if (opaque) {
                        throw new IllegalStateException(k.file() + " truth: opaque pixel " + tx + "," + ty + " has no part");
                    }
                    out[y * w + x] = PartMap.NONE;
                } else {
                    Short p = part.get(c | 0xFF000000);
                    if (p == null || !opaque) {
                        throw new IllegalStateException(k.file() + " truth: pixel " + tx + "," + ty
                                + (p == null ? " has no part's colour" : " is transparent in the drawing"));
                    }
                    out[y * w + x] = p;
                }
            }
        }
        return out;
    }

    static Path resource(String name) {
        try {
            return Path.of(RealDrawingTruth.class.getResource("/parts/" + name).toURI());
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Writes NAME-truth.png for every drawing into the given folder (default: the test resources). */
    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "src/test/resources/parts");
        Files.createDirectories(dir);
        for (String file : POLYGONS.keySet()) {
            BufferedImage drawing = PictureIO.read(dir.resolve(file));
            ImageIO.write(paint(file, drawing), "png", dir.resolve(file.replace(".png", "-truth.png")).toFile());
        }
    }
}
