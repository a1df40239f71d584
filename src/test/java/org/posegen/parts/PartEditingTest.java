package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The part brush, the cut tool and relabelling a map, on label arrays whose right answer is known. */
class PartEditingTest {
    static final int W = 100, H = 60;

    /** Part 0 left of x = split, part 1 right of it, a transparent column at x = 0. */
    static short[] halves(int split) {
        short[] l = new short[W * H];
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                l[y * W + x] = x == 0 ? PartMap.NONE : (short) (x < split ? 0 : 1);
            }
        }
        return l;
    }

    @Test
    void aCutAcrossTheWholePictureMovesTheBoundaryOntoTheStroke() {
        short[] l = halves(60); // the automatic cut is 10 px right of where it belongs
        int changed = PartCut.cut(l, W, H, 2, new float[]{50, -5, 50, 65}, 15);
        assertEquals(10 * H, changed);
        for (int y = 0; y < H; y++) {
            for (int x = 1; x < W; x++) {
                assertEquals(x < 50 ? 0 : 1, l[y * W + x], "pixel " + x + "," + y);
            }
        }
        assertEquals(PartMap.NONE, l[5 * W], "transparent stays in no part");
    }

    @Test
    void aCutChangesNothingBeyondTheStrokesEndsAndWorksBothWays() {
        short[] l = halves(40); // now the cut is 10 px left of where it belongs
        short[] before = l.clone();
        PartCut.cut(l, W, H, 2, new float[]{50, 50, 50, 20}, 15); // drawn upwards, ending inside the picture
        for (int x = 35; x < 66; x++) { // in the middle of the stroke the boundary is the stroke
            assertEquals(x < 50 ? 0 : 1, l[35 * W + x], "pixel " + x + ",35");
        }
        for (int y = 0; y < H; y++) {
            for (int x = 1; x < W; x++) {
                if (y < 20 || y >= 50) {
                    assertEquals(before[y * W + x], l[y * W + x], "beyond the stroke's ends: pixel " + x + "," + y);
                }
            }
        }
    }

    @Test
    void aStrokeOfManyPointsCutsAsItsLine() {
        short[] two = halves(60), many = halves(60);
        PartCut.cut(two, W, H, 2, new float[]{50, -5, 50, 65}, 15);
        float[] points = new float[2 * 15];
        for (int k = 0; k < 15; k++) {
            points[2 * k] = 50;
            points[2 * k + 1] = -5 + 5 * k;
        }
        PartCut.cut(many, W, H, 2, points, 15);
        assertArrayEquals(two, many);
    }

    @Test
    void aCutNearOnePartOnlyChangesNothing() {
        short[] l = halves(90);
        short[] before = l.clone();
        assertEquals(0, PartCut.cut(l, W, H, 2, new float[]{30, 0, 30, 60}, 10));
        assertArrayEquals(before, l);
        assertThrows(IllegalArgumentException.class, () -> PartCut.cut(l, W, H, 2, new float[]{1, 2}, 10));
    }

    @Test
    void theBrushGivesThePixelsUnderItToOnePartAndTheRelabelUndoesIt() {
        short[] l = halves(50);
        short[] before = l.clone();
        int changed = PartBrush.dab(l, W, H, 50, 30, 6, 0);
        assertTrue(changed > 40 && changed < 70, "about half a disc of radius 6: " + changed);
        assertEquals(0, l[30 * W + 52]);
        assertEquals(1, l[30 * W + 57], "outside the dab");
        assertEquals(0, PartBrush.dab(l, W, H, 0.5, 30, 0.4, 1), "transparent pixels stay in no part");
        PartRelabel r = PartRelabel.between(before, l);
        assertEquals(changed, r.size());
        short[] undo = l.clone();
        r.apply(undo, false);
        assertArrayEquals(before, undo);
        r.apply(undo, true);
        assertArrayEquals(l, undo);
    }

    @Test
    void aRelabelledMapKeepsItsPartsAndRefusesLabelsThatDoNotFit() {
        var c = PartMapTest.defaultCharacter();
        PartMap auto = Parts.map(c);
        short[] l = auto.labels().clone();
        int head = auto.partAt(320, 100);
        int torso = auto.partAt(320, 300);
        PartBrush.dab(l, auto.width(), auto.height(), 320, 300, 5, head);
        PartMap edited = auto.relabelled(l);
        assertEquals(head, edited.partAt(320, 300));
        assertEquals(torso, auto.partAt(320, 300), "the automatic map is unchanged");
        assertEquals(auto.bandRadius(3), edited.bandRadius(3));
        short[] opaqueGone = l.clone();
        opaqueGone[300 * auto.width() + 320] = PartMap.NONE;
        assertThrows(IllegalArgumentException.class, () -> auto.relabelled(opaqueGone));
        short[] noSuchPart = l.clone();
        noSuchPart[300 * auto.width() + 320] = (short) auto.partCount();
        assertThrows(IllegalArgumentException.class, () -> auto.relabelled(noSuchPart));
    }
}
