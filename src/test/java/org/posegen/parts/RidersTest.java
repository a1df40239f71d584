package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.SharedRenderer;

/**
 * Things drawn over or next to an arm that are not the arm stay where they hang from, and an arm
 * hidden behind the body leaves no sliver to fly off ({@link RiderFigure}, figures drawn for this
 * check, each with green sleeves and with sleeves of the shirt's colour). Measured before
 * {@link HangingRegions} and {@link HiddenLimbs} (green / shirt-coloured sleeves):
 * <ul>
 * <li>hair over the shoulders: 19 % of the hair in the head's part, 73 / 62 % in the arms' parts;
 *     after raising the right arm to 330 / 30 degrees, stray 56-75 % (now 100 % in the head's, stray
 *     0.4-5.9 %);</li>
 * <li>a bag on the hip hanging from a strap, the hand on it: 9 % of the bag in the body's part (41 % in
 *     the hand's, 50 % in the thigh's); stray 4.4 / 11.5 %, torn 27 % (now 100 %, 0.2-0.4 %, 0.4-0.6 %);</li>
 * <li>hands behind the back: the forearms' parts were outline, no pixel more than 2 px inside them,
 *     and flew off as lines above the raised arms; stray (outside the raised upper arm) 16-17 % at
 *     330 degrees (now no forearm part, 6.1-6.3 %).</li>
 * </ul>
 */
class RidersTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    static RiggedCharacter character(RiderFigure f) {
        return RiggedCharacter.bind(f.picture, f.rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    @ParameterizedTest
    @ValueSource(booleans = {false, true})
    void hairOverTheShouldersStaysWithTheHead(boolean sameColour) {
        RiderFigure f = RiderFigure.draw(RiderFigure.Kind.HAIR, sameColour);
        PartMap map = Parts.map(character(f));
        PartGroups g = map.groups();
        int head = g.partOf(f.rig.indexOf("head"));
        double inHead = share(f, map, head), inArms = 0;
        for (String bone : new String[]{"upper_arm_l", "lower_arm_l", "upper_arm_r", "lower_arm_r"}) {
            inArms += share(f, map, g.partOf(f.rig.indexOf(bone)));
        }
        assertTrue(inHead >= 0.9, "sleeves of the shirt's colour " + sameColour + ": " + inHead + " of the hair in the head's part");
        assertTrue(inArms <= 0.02, "sleeves of the shirt's colour " + sameColour + ": " + inArms + " of the hair in the arms' parts");
        raise(f, 0.08, 0.05);
    }

    @ParameterizedTest
    @ValueSource(booleans = {false, true})
    void aBagOnAStrapStaysWithTheBody(boolean sameColour) {
        RiderFigure f = RiderFigure.draw(RiderFigure.Kind.BAG, sameColour);
        PartMap map = Parts.map(character(f));
        double onBody = share(f, map, 0);
        assertTrue(onBody >= 0.9, "sleeves of the shirt's colour " + sameColour + ": " + onBody + " of the bag in the body's part");
        raise(f, 0.05, 0.05);
    }

    @ParameterizedTest
    @ValueSource(booleans = {false, true})
    void handsBehindTheBackLeaveNoSliverToFlyOff(boolean sameColour) {
        RiderFigure f = RiderFigure.draw(RiderFigure.Kind.BEHIND, sameColour);
        PartMap map = Parts.map(character(f));
        int[] deepest = deepestPixel(map);
        for (int p = 1; p < deepest.length; p++) {
            assertTrue(deepest[p] < 0 || deepest[p] >= 4, "sleeves of the shirt's colour " + sameColour + ": "
                    + map.groups().name(p) + " is a sliver (no pixel " + 4 + " px inside it, deepest " + deepest[p] + ")");
        }
        raise(f, 0.1, 0.05);
    }

    /** Per part how far (whole pixels, chamfer) its pixel deepest inside it lies from every pixel not its own; -1 for an empty part. */
    private static int[] deepestPixel(PartMap map) {
        int w = map.width(), h = map.height();
        int[] out = new int[map.partCount()];
        for (int p = 0; p < out.length; p++) {
            boolean[] other = new boolean[w * h];
            boolean any = false;
            for (int i = 0; i < other.length; i++) {
                other[i] = map.labels()[i] != p;
                any |= !other[i];
            }
            int[] d = Chamfer.distance(w, h, other);
            int best = 0;
            for (int i = 0; i < d.length; i++) {
                best = other[i] ? best : Math.max(best, d[i]);
            }
            out[p] = any ? best / Chamfer.UNIT : -1;
        }
        return out;
    }

    /** Of the rider's fill pixels, the share in part p. */
    private static double share(RiderFigure f, PartMap map, int p) {
        int in = 0, all = 0;
        for (int i = 0; i < f.rider.length; i++) {
            if (f.rider[i]) {
                all++;
                in += map.labels()[i] == p ? 1 : 0;
            }
        }
        return (double) in / all;
    }

    /** Raises the right arm to 330 and 30 degrees: stray and torn ({@link ArmRaise}) with parts within the limits, and large without. */
    private static void raise(RiderFigure f, double strayLimit, double tornLimit) {
        for (double angle : new double[]{330, 30}) {
            RiggedCharacter c = character(f);
            ArmRaise.Raise parts = ArmRaise.raise(GL.get(), c, PartedCharacter.of(c, Parts.map(c)), f.armR, angle);
            assertTrue(parts.stray() <= strayLimit, "arm to " + angle + ": stray with parts " + parts.stray());
            assertTrue(parts.torn() <= tornLimit, "arm to " + angle + ": torn with parts " + parts.torn());
            double none = ArmRaise.raise(GL.get(), character(f), null, f.armR, angle).stray();
            assertTrue(none > 0.10, "arm to " + angle + ": without parts the body is dragged along (" + none + "), or the case shows nothing");
        }
    }
}
