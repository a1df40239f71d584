package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.SharedRenderer;

/**
 * When the legs spread (as in {@code cheer}) or stride (as in {@code walk}), the body does not open
 * between them: on the synthetic figures in trousers, skirt and shorts, the default character and
 * the real drawings with hand-placed and fitted rigs, at most {@link #MAX_GAP} of the expected body
 * near the hips ({@link LegMove}) is left transparent with parts (before {@link Crotch} and {@link LegHinge}: up to 11.6 %).
 */
class LegMoveTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    /** Largest gap share for a spread or a stride (the worst measured: 3.0 %, the checked shorts' stride, whose hem dips below the rest one between the legs). */
    static final double MAX_GAP = 0.04;

    @Test
    void spreadingOrStridingLegsLeaveNoWedgeBetweenThem() {
        StringBuilder bad = new StringBuilder();
        for (LegMoveTable.LegCase lc : LegMoveTable.figures()) {
            PartFigures.Figure f = lc.figure();
            RiggedCharacter c = f.character();
            PartedCharacter pc = PartedCharacter.of(c);
            for (LegMove.Move m : LegMove.MOVES) {
                if (!(m.left() < 0 && m.right() > 0)) {
                    continue; // both thighs outward (spread, stride); a thigh turned inward or up uncovers the hip's outline, which this does not fix
                }
                LegMove.Result res = LegMove.measure(GL.get(), c, pc, m, lc.drawnCrotchY());
                if (res.gapShare() > MAX_GAP) {
                    bad.append(String.format(java.util.Locale.ROOT, "%s %s: %.1f %% (%d px); ", f.name(), m.name(), 100 * res.gapShare(), res.gap()));
                }
            }
        }
        assertTrue(bad.length() == 0, "the body opens near the hips: " + bad);
    }
}
