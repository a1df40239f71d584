package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.render.OffscreenRenderer;
import org.posegen.testutil.GlTestSupport;

/** The stray-pixel target on two real public-domain drawings whose arms touch the body. */
class RealDrawingsTest {
    @BeforeEach
    void needGl() {
        GlTestSupport.assumeGl();
    }

    @Test
    void raisingAnArmThatTouchesTheBodyLeavesAtMostFivePercentStrayWithParts() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                double none = RealDrawings.measure(r, k, false).stray(), auto = RealDrawings.measure(r, k, true).stray();
                assertTrue(auto <= 0.05, k.file() + ": stray with parts " + auto);
                assertTrue(none > 0.10, k.file() + ": without parts the body is dragged along (" + none + "), or the case shows nothing");
            }
        }
    }
}
