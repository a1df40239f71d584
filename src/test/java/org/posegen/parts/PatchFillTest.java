package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Random;
import java.util.Set;
import java.util.function.IntBinaryOperator;

import org.junit.jupiter.api.Test;

class PatchFillTest {
    private static final int RED = 0xC43E3A, CREAM = 0xFAECC8, BLUE = 0x3C5AAA;
    /** The nearest-pixel fill, which looks at no pixel it does not copy. */
    static final PixelFill NEAREST = (rgb, seen, known, wanted, w, h) -> NearestFill.fill(rgb, known, wanted, w, h);

    /** A pattern painted over a box, a rectangular hole in it, and the truth the hole hides. */
    private record Case(int w, int h, int[] truth, boolean[] known, boolean[] wanted) {
        static Case of(int w, int h, IntBinaryOperator pattern, int hx0, int hy0, int hx1, int hy1) {
            int[] truth = new int[w * h];
            boolean[] known = new boolean[w * h], wanted = new boolean[w * h];
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int i = y * w + x;
                    truth[i] = pattern.applyAsInt(x, y);
                    wanted[i] = x >= hx0 && x < hx1 && y >= hy0 && y < hy1;
                    known[i] = !wanted[i];
                }
            }
            return new Case(w, h, truth, known, wanted);
        }

        /** The picture as a fill gets it: the hole black. */
        int[] input() {
            int[] rgb = truth.clone();
            for (int i = 0; i < rgb.length; i++) {
                if (wanted[i]) {
                    rgb[i] = 0;
                }
            }
            return rgb;
        }

        /** Mean largest-channel difference from the truth over the hole, after the fill. */
        double error(PixelFill fill) {
            int[] rgb = input();
            fill.fill(rgb, known, known, wanted, w, h);
            double sum = 0;
            int n = 0;
            for (int i = 0; i < rgb.length; i++) {
                if (wanted[i]) {
                    sum += ArmRaise.maxChannelDiff(0xFF000000 | rgb[i], 0xFF000000 | truth[i]);
                    n++;
                }
            }
            return sum / n;
        }
    }

    private static IntBinaryOperator checks(int size) {
        return (x, y) -> ((x / size + y / size) & 1) == 0 ? RED : CREAM;
    }

    @Test
    void aCheckedShirtContinuesUnderAnArmOverItsSide() {
        // an arm 20 px wide over the right side of a 120 x 140 torso of 10 px checks
        Case c = Case.of(120, 140, checks(10), 100, 10, 120, 120);
        double patch = c.error(PatchFill::fill), nearest = c.error(NEAREST);
        assertTrue(nearest > 60, "the nearest fill repeats the last column: off by " + nearest);
        assertTrue(patch < 0.3 * nearest, "patch fill off by " + patch + ", nearest fill by " + nearest);
    }

    @Test
    void stripesAcrossAHoleInsideThePartContinue() {
        // vertical stripes of three colours, 7 px each, a 30 x 50 hole in the middle
        int[] colours = {RED, CREAM, BLUE};
        Case c = Case.of(140, 120, (x, y) -> colours[(x / 7) % 3], 55, 35, 85, 85);
        double patch = c.error(PatchFill::fill), nearest = c.error(NEAREST);
        assertTrue(patch < 0.3 * nearest, "patch fill off by " + patch + ", nearest fill by " + nearest);
    }

    @Test
    void aHoleTooLargeToImproveAtFullSizeStillContinuesTheChecks() {
        // 40 000 pixels to fill: more than a level is improved at, so full size only takes the coarser offsets
        Case c = Case.of(400, 400, checks(16), 100, 100, 300, 300);
        assertTrue(40_000 > PatchFill.ITERATE_MAX);
        double patch = c.error(PatchFill::fill), nearest = c.error(NEAREST);
        assertTrue(patch < 0.5 * nearest, "patch fill off by " + patch + ", nearest fill by " + nearest);
    }

    @Test
    void onlyTheWantedUnknownPixelsChangeAndEachTakesAKnownColour() {
        int w = 90, h = 70;
        Random random = new Random(7);
        int[] rgb = new int[w * h];
        boolean[] known = new boolean[w * h], wanted = new boolean[w * h];
        for (int i = 0; i < rgb.length; i++) {
            int x = i % w, y = i / w;
            rgb[i] = random.nextInt(1 << 24);
            boolean hole = (x - 45) * (x - 45) + (y - 35) * (y - 35) < 400;
            known[i] = !hole && random.nextInt(10) > 0;   // some unknown specks outside the hole too
            wanted[i] = hole ? random.nextInt(5) > 0 : random.nextBoolean();
        }
        int[] before = rgb.clone();
        Set<Integer> knownColours = new HashSet<>();
        for (int i = 0; i < rgb.length; i++) {
            if (known[i]) {
                knownColours.add(rgb[i]);
            }
        }
        PatchFill.fill(rgb, known, known, wanted, w, h);
        int changed = 0;
        for (int i = 0; i < rgb.length; i++) {
            if (known[i] || !wanted[i]) {
                assertEquals(before[i], rgb[i], "pixel " + i + " is not one to fill but changed");
            } else {
                assertTrue(knownColours.contains(rgb[i]), "pixel " + i + " took a colour no known pixel has");
                changed += rgb[i] != before[i] ? 1 : 0;
            }
        }
        assertTrue(changed > 500, "filled " + changed);
    }

    @Test
    void theSameInputGivesTheSameFill() {
        Case c = Case.of(120, 140, checks(10), 100, 10, 120, 120);
        int[] a = c.input(), b = c.input();
        PatchFill.fill(a, c.known(), c.known(), c.wanted(), c.w(), c.h());
        PatchFill.fill(b, c.known(), c.known(), c.wanted(), c.w(), c.h());
        assertArrayEquals(a, b);
    }

    @Test
    void withNoKnownPixelNothingChanges() {
        int[] rgb = {1, 2, 3, 4, 5, 6};
        boolean[] none = new boolean[6], all = {true, true, true, true, true, true};
        PatchFill.fill(rgb, none, none, all, 3, 2);
        assertArrayEquals(new int[]{1, 2, 3, 4, 5, 6}, rgb);
    }
}
