package org.posegen.parts;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import javax.imageio.ImageIO;

import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;

/** Prints the README's leg-move table (gap near the hips per figure, rig and move, with and without parts) and writes the posed renders with the gap in red (not a test; needs GL). */
public final class LegMoveTable {
    private LegMoveTable() {
    }

    static List<PartFigures.Figure> figures() {
        List<PartFigures.Figure> out = new ArrayList<>();
        for (LegFigure.Kind k : LegFigure.Kind.values()) {
            out.add(LegFigure.figure(k));
        }
        out.add(new PartFigures.Figure("default character", PartMapTest::defaultCharacter));
        for (RealDrawings.Case k : RealDrawings.CASES) {
            for (RealDrawings.Rig how : RealDrawings.Rig.values()) {
                out.add(new PartFigures.Figure(k.file().replace(".png", "") + ", " + how.name().toLowerCase(Locale.ROOT) + " rig",
                        () -> RealDrawings.character(k, how)));
            }
        }
        return out;
    }

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/leg-move");
        Files.createDirectories(dir);
        boolean none = args.length > 1 && args[1].equals("none");
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (PartFigures.Figure f : figures()) {
                RiggedCharacter c = f.character();
                PartedCharacter pc = PartedCharacter.of(c);
                StringBuilder row = new StringBuilder("| " + f.name() + " |");
                for (LegMove.Move m : LegMove.MOVES) {
                    LegMove.Result auto = LegMove.measure(r, c, pc, m);
                    row.append(String.format(Locale.ROOT, " %.1f%% (%d/%d)", 100 * auto.gapShare(), auto.gap(), auto.expected()));
                    if (none) {
                        LegMove.Result one = LegMove.measure(r, c, null, m);
                        row.append(String.format(Locale.ROOT, " none %.1f%%", 100 * one.gapShare()));
                    }
                    row.append(" |");
                    BufferedImage img = auto.posed();
                    for (int i = 0; i < auto.gapMask().length; i++) {
                        if (auto.gapMask()[i]) {
                            img.setRGB(i % img.getWidth(), i / img.getWidth(), 0xFFFF0000);
                        }
                    }
                    ImageIO.write(img, "png", dir.resolve(f.name().replaceAll("[^a-z0-9]+", "-") + "-" + m.name() + ".png").toFile());
                }
                System.out.println(row);
            }
        }
    }
}
