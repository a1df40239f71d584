package org.posegen.parts;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import javax.imageio.ImageIO;

import org.posegen.render.OffscreenRenderer;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/** Prints the README's arm-raise table for every method, with and without parts (not a test; needs GL). */
public final class ArmRaiseTable {
    private ArmRaiseTable() {
    }

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "target/arm-raise");
        Files.createDirectories(dir);
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (int v = 0; v < 4; v++) {
                HangingArmFigure f = HangingArmFigure.draw(v);
                for (double angle : new double[]{290, 330}) {
                    for (SkinningMethod m : SkinningMethod.values()) {
                        for (BlendMode b : BlendMode.values()) {
                            for (boolean parts : new boolean[]{false, true}) {
                                ArmRaise.Result res = ArmRaise.measure(r, f, BindSettings.defaults().withMethod(m).withBlend(b), parts, angle);
                                System.out.printf(Locale.ROOT, "| %d | %.0f | %s %s | %s | %.1f%% | %.2f | %.1f%% | %.0f | %.1f%% |%n", v, angle,
                                        m.id(), b.name().toLowerCase(Locale.ROOT), parts ? "auto" : "none", 100 * res.strayShare(),
                                        res.torsoDiff(), 100 * res.coveredOpaque(), res.coveredColourDiff(), 100 * res.torn());
                                if (m == SkinningMethod.CONTOUR && b == BlendMode.LINEAR) {
                                    ImageIO.write(res.posed(), "png", dir.resolve("figure" + v + "-" + (int) angle + "-" + (parts ? "auto" : "none") + ".png").toFile());
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}
