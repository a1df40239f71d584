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

    /**
     * Stray and torn ({@link ArmRaise#torn}: the body left transparent where nothing lies over it
     * any more, which stray does not see) at most 5 % of the arm's area, with the arm raised to 330
     * degrees and, above the shoulder, to 30. Before the body side of {@link JointCut} kept the chest
     * beside the sleeve, the police officer's fitted rig tore 8.0 % and 10.9 % (the upper arm took
     * the chest up to the collar; 0.3 % and 0.6 % with the hand-placed rig).
     */
    @Test
    void raisingAnArmThatTouchesTheBodyLeavesAtMostFivePercentStrayOrTornWithParts() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                for (RealDrawings.Rig how : RealDrawings.Rig.values()) {
                    double none = RealDrawings.measure(r, k, how, false).stray();
                    assertTrue(none > 0.10, k.file() + ", " + how + " rig: without parts the body is dragged along (" + none
                            + "), or the case shows nothing");
                    for (double angle : new double[]{k.angle(), 30}) {
                        RealDrawings.Result parts = RealDrawings.measure(r, k.raisedTo(angle), how, true);
                        String what = k.file() + ", " + how + " rig, arm to " + angle + ": ";
                        assertTrue(parts.stray() <= 0.05, what + "stray with parts " + parts.stray());
                        assertTrue(parts.torn() <= 0.05, what + "torn with parts " + parts.torn());
                    }
                }
            }
        }
    }

    @Test
    void theAutomaticPartsMatchTheTrueOnes() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                check(r, k, RealDrawings.Rig.HAND, 0.85, 0.70, 0.78, 0.75, 0.55);
            }
        }
    }

    /**
     * With the fit's rigs the parts follow the fitted joints, which differ from the truth's cuts:
     * the fitted hips sit lower than the hip joints the true thighs start at (thighs 0.53-0.63, and
     * the torso takes the trousers' top: torso 0.71 for the police officer), and the doctor's
     * fitted left shoulder sits 26 px below the hand-placed one, so her sleeve's top stays with the
     * torso (upper arm 0.54). The arms, which are raised, match as well as with hand-placed rigs.
     * Measured before {@link JointCut}'s body side kept the chest: the police officer's right upper
     * arm 0.47, her whole right arm 0.62, torso 0.64; the doctor's right upper arm 0.65.
     */
    @Test
    void theAutomaticPartsOfTheFittedRigsMatchTheTrueOnes() {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            for (RealDrawings.Case k : RealDrawings.CASES) {
                check(r, k, RealDrawings.Rig.FITTED, 0.70, 0.50, 0.78, 0.70, 0.50);
            }
        }
    }

    private static void check(OffscreenRenderer r, RealDrawings.Case k, RealDrawings.Rig how, double torso, double upperArm,
                              double wholeArm, double forearmFloor, double any) {
        RealDrawings.Result res = RealDrawings.measure(r, k, how, true);
        PartGroups g = PartGroups.of(RealDrawings.character(k, how).rig());
        SkeletonData rig = g.rig();
        double[] iou = res.iou();
        String what = k.file() + ", " + how + " rig: ";
        assertTrue(iou[0] >= torso, what + "torso overlap " + iou[0]);
        for (String side : new String[]{"l", "r"}) {
            double arm = res.armIou(side);
            assertTrue(arm >= wholeArm, what + "arm " + side + " overlap " + arm);
            int upper = g.partOf(rig.indexOf("upper_arm_" + side)), forearm = g.partOf(rig.indexOf("lower_arm_" + side));
            assertTrue(iou[upper] >= upperArm, what + g.name(upper) + " overlap " + iou[upper]);
            assertTrue(iou[forearm] >= forearmFloor, what + g.name(forearm) + " overlap " + iou[forearm]);
        }
        for (int p = 0; p < g.partCount(); p++) {
            assertTrue(iou[p] >= any, what + g.name(p) + " overlap " + iou[p]);
        }
    }
}
