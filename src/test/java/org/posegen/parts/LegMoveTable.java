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

    /**
     * A figure and the row where its legs are drawn apart, when that lies above the top of the
     * background between them (NaN: it does not), in the figure's picture pixels.
     */
    record LegCase(PartFigures.Figure figure, double drawnCrotchY) {
    }

    /**
     * The police officer's trouser legs touch down to the knees, with a line drawn between them from
     * row 424 of {@code police.png} (placed by hand on a 4x crop) down: her legs part from there.
     */
    static final double POLICE_CROTCH_Y = 424;

    static List<LegCase> figures() {
        List<LegCase> out = new ArrayList<>();
        for (LegFigure.Kind k : LegFigure.Kind.values()) {
            out.add(new LegCase(LegFigure.figure(k), Double.NaN));
        }
        out.add(new LegCase(new PartFigures.Figure("default character", PartMapTest::defaultCharacter), Double.NaN));
        for (RealDrawings.Case k : RealDrawings.CASES) {
            for (RealDrawings.Rig how : RealDrawings.Rig.values()) {
                out.add(new LegCase(new PartFigures.Figure(k.file().replace(".png", "") + ", " + how.name().toLowerCase(Locale.ROOT) + " rig",
                        () -> RealDrawings.character(k, how)),
                        k.file().equals("police.png") ? POLICE_CROTCH_Y + RealDrawings.MARGIN : Double.NaN));
            }
        }
        return out;
    }

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/leg-move");
        Files.createDirectories(dir);
        boolean none = args.length > 1 && args[1].equals("none");
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (LegCase lc : figures()) {
                PartFigures.Figure f = lc.figure();
                RiggedCharacter c = f.character();
                PartedCharacter pc = PartedCharacter.of(c);
                StringBuilder row = new StringBuilder("| " + f.name() + " |");
                for (LegMove.Move m : LegMove.MOVES) {
                    LegMove.Result auto = LegMove.measure(r, c, pc, m, lc.drawnCrotchY());
                    row.append(String.format(Locale.ROOT, " %.1f%% (%d/%d)", 100 * auto.gapShare(), auto.gap(), auto.expected()));
                    if (none) {
                        LegMove.Result one = LegMove.measure(r, c, null, m, lc.drawnCrotchY());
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
