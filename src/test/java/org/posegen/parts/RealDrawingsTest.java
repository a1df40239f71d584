package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.render.OffscreenRenderer;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.GlTestSupport;

/**
 * The automatic parts of two real public-domain drawings whose arms touch the body against their
 * true part maps ({@link RealDrawingTruth}), with the rigs placed by hand and with the automatic
 * fit's rigs (what a user gets by default; their joints are not exact: the police officer's fitted
 * hand runs past her drawn hand onto the belt and the trousers): the stray-pixel target with
 * the true arm, and how well each part matches.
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
                for (RealDrawings.Rig how : RealDrawings.Rig.values()) {
                    double none = RealDrawings.measure(r, k, how, false).stray(), auto = RealDrawings.measure(r, k, how, true).stray();
                    assertTrue(auto <= 0.05, k.file() + ", " + how + " rig: stray with parts " + auto);
                    assertTrue(none > 0.10, k.file() + ", " + how + " rig: without parts the body is dragged along (" + none
                            + "), or the case shows nothing");
                }
            }
        }
    }

    @Test
    void theAutomaticPartsMatchTheTrueOnes() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                check(r, k, RealDrawings.Rig.HAND, 0.85, 0.78, 0.75, 0.55);
            }
        }
    }

    /**
     * With the fit's rigs the parts follow the fitted joints, which differ from the truth's cuts
     * (the fitted hips sit lower than the hip joints the true thighs start at, the shoulders flatter),
     * so the floors are lower; what the test holds is that every part still overlaps its true one
     * and the arms, which are raised, largely do.
     */
    @Test
    void theAutomaticPartsOfTheFittedRigsMatchTheTrueOnes() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                check(r, k, RealDrawings.Rig.FITTED, 0.55, 0.60, 0.65, 0.40);
            }
        }
    }

    private static void check(OffscreenRenderer r, RealDrawings.Case k, RealDrawings.Rig how, double torso, double wholeArm,
                              double forearmFloor, double any) {
        RealDrawings.Result res = RealDrawings.measure(r, k, how, true);
        PartGroups g = PartGroups.of(RealDrawings.character(k, how).rig());
        SkeletonData rig = g.rig();
        double[] iou = res.iou();
        String what = k.file() + ", " + how + " rig: ";
        assertTrue(iou[0] >= torso, what + "torso overlap " + iou[0]);
        for (String side : new String[]{"l", "r"}) {
            double arm = res.armIou(side);
            assertTrue(arm >= wholeArm, what + "arm " + side + " overlap " + arm);
            int forearm = g.partOf(rig.indexOf("lower_arm_" + side));
            assertTrue(iou[forearm] >= forearmFloor, what + g.name(forearm) + " overlap " + iou[forearm]);
        }
        for (int p = 0; p < g.partCount(); p++) {
            assertTrue(iou[p] >= any, what + g.name(p) + " overlap " + iou[p]);
        }
    }
}
