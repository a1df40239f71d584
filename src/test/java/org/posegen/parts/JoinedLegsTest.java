package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.SharedRenderer;

/**
 * A garment drawn round both legs ({@link GarmentFigure}: a long skirt, a coat to the knees, trousers
 * touching to the knees as one shape; outlined and flat) stays one piece when the legs spread, stride
 * or one goes up as in {@code sit}: no wedge opens up its middle and its pieces do not part; trousers
 * touching to the knees, drawn as one shape or as two legs each in its outline, leave no tongue of
 * trouser hanging between the legs ({@link GarmentMove}); dark trousers touching along their whole
 * length, a dark line between them and shoes touching, part from the line's top as two legs instead
 * of stretching into one tent of cloth. Before {@link JoinedLegs}: the skirt's gap up to 2.7 %, the
 * garment's pieces 22-124 px apart, strays up to 4.2 % of a leg; before the line may begin above the
 * shoes, the whole-length trousers' strays 22.7 / 51.0 / 45.9 % (spread, stride,
 * sit): one tent of cloth.
 */
class JoinedLegsTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    /** Largest share of a garment's rows left open between its sides. */
    static final double MAX_GAP = 0.01;
    /** Largest share of a leg's area of its colour hanging where no leg is. */
    static final double MAX_STRAY = 0.02;
    /** Largest distance between two pieces of the garment at one point, in pixels. */
    static final double MAX_TORN = 0.01;

    @Test
    void aGarmentRoundBothLegsStaysOnePieceAndNoTongueHangsBetweenThem() {
        StringBuilder bad = new StringBuilder(), all = new StringBuilder();
        for (GarmentFigure.Kind kind : GarmentFigure.Kind.values()) {
            for (boolean outlined : new boolean[]{true, false}) {
                if (kind == GarmentFigure.Kind.TROUSERS_WHOLE && !outlined) {
                    continue; // no line and no gap at all: nothing tells two legs from one piece
                }
                GarmentFigure f = GarmentFigure.draw(kind, outlined);
                RiggedCharacter c = f.figure().character();
                PartedCharacter pc = PartedCharacter.of(c);
                boolean onePiece = kind != GarmentFigure.Kind.TROUSERS_LINE && kind != GarmentFigure.Kind.TROUSERS_WHOLE;
                for (LegMove.Move m : LegMove.MOVES) {
                    GarmentMove.Result r = GarmentMove.measure(GL.get(), f, c, pc, m);
                    String line = String.format(Locale.ROOT, "%s %s: gap %.1f %%, stray %.1f %%, torn %.2f px; ", f.name(), m.name(),
                            100 * r.gap(), 100 * r.stray(), r.torn());
                    all.append(line);
                    if ((onePiece && (r.gap() > MAX_GAP || r.torn() > MAX_TORN)) || r.stray() > MAX_STRAY) {
                        bad.append(line);
                    }
                }
            }
        }
        System.out.println(all);
        assertTrue(bad.length() == 0, "garments round both legs open or hang between them: " + bad);
    }

    @Test
    void theCrotchLineIsTheHemTheGapOrTheTopOfALineBetweenTheLegs() {
        for (GarmentFigure.Kind kind : GarmentFigure.Kind.values()) {
            GarmentFigure f = GarmentFigure.draw(kind, true);
            RiggedCharacter c = f.figure().character();
            PartedCharacter pc = PartedCharacter.of(c);
            JoinedLegs legs = pc.layers().legs();
            assertEquals(1, legs.pairCount(), f.name());
            JoinedLegs.Pair pair = legs.pair(0);
            double jointY = c.rig().bone(c.rig().indexOf("upper_leg_l")).startY();
            double crotchY = pair.my + pair.crotch * pair.uy;
            if (kind == GarmentFigure.Kind.TROUSERS_LINE || kind == GarmentFigure.Kind.TROUSERS_WHOLE) {
                // the line between the legs runs up to the shirt's hem: the legs are apart from there on
                assertTrue(crotchY < GarmentFigure.TY1 + 4, f.name() + ": crotch line at " + crotchY);
            } else {
                assertEquals(f.crotchY, crotchY, 3, f.name() + ": crotch line (joints at " + jointY + ")");
            }
        }
    }
}
