package org.posegen.parts;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import javax.imageio.ImageIO;

import org.posegen.render.OffscreenRenderer;

/**
 * Prints the README's rows for the real drawings and writes, per drawing, the picture, the arm
 * raised without parts and with parts side by side on white, and its part map as map-FILE (not a test; needs GL).
 */
public final class RealDrawingsTable {
    private RealDrawingsTable() {
    }

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/real-drawings");
        Files.createDirectories(dir);
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                RealDrawings.Result none = RealDrawings.measure(r, k, false), auto = RealDrawings.measure(r, k, true);
                System.out.printf(Locale.ROOT, "| %s, %s to %.0f° | %.1f %% | %.1f %% |%n", k.what(), k.upperArm(), k.angle(),
                        100 * none.stray(), 100 * auto.stray());
                BufferedImage[] row = {none.rest(), none.posed(), auto.posed()};
                int w = row[0].getWidth(), h = row[0].getHeight();
                BufferedImage out = new BufferedImage(3 * w, h, BufferedImage.TYPE_INT_RGB);
                Graphics2D g = out.createGraphics();
                g.setColor(Color.WHITE);
                g.fillRect(0, 0, 3 * w, h);
                for (int i = 0; i < 3; i++) {
                    g.drawImage(row[i], i * w, 0, null);
                }
                g.dispose();
                ImageIO.write(out, "png", dir.resolve(k.file()).toFile());
                ImageIO.write(PartMapImage.of(Parts.map(RealDrawings.character(k))), "png", dir.resolve("map-" + k.file()).toFile());
            }
        }
    }
}
