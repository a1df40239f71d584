package org.posegen.parts;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import javax.imageio.ImageIO;

import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;

/** Prints {@link GarmentMove}'s numbers per garment figure and leg move and writes the posed renders (not a test; needs GL). */
public final class GarmentTable {
    private GarmentTable() {
    }

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/garment-move");
        Files.createDirectories(dir);
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (GarmentFigure.Kind kind : GarmentFigure.Kind.values()) {
                for (boolean outlined : new boolean[]{true, false}) {
                    GarmentFigure f = GarmentFigure.draw(kind, outlined);
                    RiggedCharacter c = f.figure().character();
                    PartedCharacter pc = PartedCharacter.of(c);
                    StringBuilder row = new StringBuilder("| " + f.name() + " |");
                    for (LegMove.Move m : LegMove.MOVES) {
                        GarmentMove.Result res = GarmentMove.measure(r, f, c, pc, m);
                        row.append(String.format(Locale.ROOT, " %.1f %% / %.1f %% / %.1f px |", 100 * res.gap(), 100 * res.stray(), res.torn()));
                        ImageIO.write(res.posed(), "png", dir.resolve(f.name().replaceAll("[^a-z0-9]+", "-") + "-" + m.name() + ".png").toFile());
                    }
                    System.out.println(row);
                }
            }
        }
    }
}
