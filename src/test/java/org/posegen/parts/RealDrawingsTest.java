package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.render.OffscreenRenderer;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.GlTestSupport;

/**
 * The automatic parts of two real public-domain drawings whose arms touch the body against their
 * true part maps ({@link RealDrawingTruth}): the stray-pixel target with the true arm, and
 * how well each part matches.
 */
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

    @Test
    void theAutomaticPartsMatchTheTrueOnes() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                RealDrawings.Result res = RealDrawings.measure(r, k, true);
                PartGroups g = PartGroups.of(RealDrawings.character(k).rig());
                SkeletonData rig = g.rig();
                double[] iou = res.iou();
                assertTrue(iou[0] >= 0.85, k.file() + ": torso overlap " + iou[0]);
                for (String side : new String[]{"l", "r"}) {
                    double arm = res.armIou(side);
                    assertTrue(arm >= 0.78, k.file() + ": arm " + side + " overlap " + arm);
                    int forearm = g.partOf(rig.indexOf("lower_arm_" + side));
                    assertTrue(iou[forearm] >= 0.75, k.file() + ": " + g.name(forearm) + " overlap " + iou[forearm]);
                }
                for (int p = 0; p < g.partCount(); p++) {
                    assertTrue(iou[p] >= 0.55, k.file() + ": " + g.name(p) + " overlap " + iou[p]);
                }
            }
        }
    }
}
