package org.posegen.parts;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import javax.imageio.ImageIO;

import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;

/**
 * Prints the README's rows for the real drawings, with the rigs placed by hand and with the
 * automatic fit's, and writes, per drawing and rig, the picture, the arm raised without parts and
 * with parts side by side on white, its part map as map-FILE, where it differs from the truth as
 * wrong-FILE and the holes the torn share counts, in red on the posed render, as torn-FILE (FILE with "fitted-" before it for the fit's rig; not a test; needs GL).
 */
public final class RealDrawingsTable {
    private RealDrawingsTable() {
    }

    /** The drawing faded, and in the automatic part's colour each pixel where it differs from the truth. */
    static BufferedImage disagreement(RiggedCharacter c, PartMap map, short[] truth) {
        int w = map.width(), h = map.height();
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = y * w + x, l = map.labels()[i], p = c.picture().getRGB(x, y);
                int a = p >>> 24, grey = 255 - a * (255 - ((p >> 8) & 0xFF)) / 255 / 3;
                out.setRGB(x, y, l >= 0 && l != truth[i] ? PartMapImage.colour(l) : grey * 0x010101);
            }
        }
        return out;
    }

    /** The arm raised with parts on white, with the pixels {@link ArmRaise#torn} counts in red. */
    static BufferedImage holes(RealDrawings.Result res) {
        BufferedImage posed = res.posed();
        int w = posed.getWidth(), h = posed.getHeight();
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D gr = out.createGraphics();
        gr.setColor(Color.WHITE);
        gr.fillRect(0, 0, w, h);
        gr.drawImage(posed, 0, 0, null);
        gr.dispose();
        for (int i = 0; i < w * h; i++) {
            if (res.tornPixels()[i]) {
                out.setRGB(i % w, i / w, 0xFF0000);
            }
        }
        return out;
    }

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/real-drawings");
        Files.createDirectories(dir);
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                for (RealDrawings.Rig how : RealDrawings.Rig.values()) {
                    RealDrawings.Result none = RealDrawings.measure(r, k, how, false), auto = RealDrawings.measure(r, k, how, true);
                    PartGroups g = PartGroups.of(RealDrawings.character(k, how).rig());
                    StringBuilder row = new StringBuilder(String.format(Locale.ROOT, "| %s | %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% |", k.what(),
                            how == RealDrawings.Rig.HAND ? "by hand" : "fitted", 100 * none.stray(), 100 * auto.stray(),
                            100 * none.torn(), 100 * auto.torn()));
                    StringBuilder head = new StringBuilder("| drawing | rig | stray, no parts | stray, parts | torn, no parts | torn, parts |");
                    for (int p = 0; p < g.partCount(); p++) {
                        head.append(' ').append(g.name(p)).append(" |");
                        row.append(String.format(Locale.ROOT, " %.2f |", auto.iou()[p]));
                    }
                    head.append(" arm_l | arm_r |");
                    row.append(String.format(Locale.ROOT, " %.2f | %.2f |", auto.armIou("l"), auto.armIou("r")));
                    System.out.println(head);
                    System.out.println(row);
                    BufferedImage[] pics = {none.rest(), none.posed(), auto.posed()};
                    int w = pics[0].getWidth(), h = pics[0].getHeight();
                    BufferedImage out = new BufferedImage(3 * w, h, BufferedImage.TYPE_INT_RGB);
                    Graphics2D gr = out.createGraphics();
                    gr.setColor(Color.WHITE);
                    gr.fillRect(0, 0, 3 * w, h);
                    for (int i = 0; i < 3; i++) {
                        gr.drawImage(pics[i], i * w, 0, null);
                    }
                    gr.dispose();
                    String file = (how == RealDrawings.Rig.HAND ? "" : "fitted-") + k.file();
                    ImageIO.write(out, "png", dir.resolve(file).toFile());
                    RiggedCharacter c = RealDrawings.character(k, how);
                    PartMap map = Parts.map(c);
                    ImageIO.write(PartMapImage.of(map), "png", dir.resolve("map-" + file).toFile());
                    ImageIO.write(disagreement(c, map, RealDrawingTruth.labels(k, c.picture(), map.groups())), "png",
                            dir.resolve("wrong-" + file).toFile());
                    ImageIO.write(holes(auto), "png", dir.resolve("torn-" + file).toFile());
                }
            }
        }
    }
}
