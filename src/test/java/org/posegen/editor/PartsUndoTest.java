package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.posegen.editor.document.Mode;
import org.posegen.parts.PartedCharacter;

/**
 * Undo and redo of part edits (the cut tool, the part brush, the parts setting) and of a weight
 * brush stroke bring back the
 * part map and the parted character cut before at once: nothing is cut again and no automatic map
 * is computed again (counted, not timed).
 */
class PartsUndoTest extends PoseDocumentTestBase {
    /** Turns the parts on and waits for the first cut. */
    private PartedCharacter partsOn() {
        model.bindNow();
        model.parts().setOn(true);
        thread.awaitParts(model);
        PartedCharacter pc = model.parts().shown();
        assertNotNull(pc);
        return pc;
    }

    /** The parts shown now, which must be there without waiting: not being cut. */
    private PartedCharacter shownAtOnce() {
        assertFalse(model.parts().cutting(), "cut again in the background");
        PartedCharacter pc = model.parts().shown();
        assertNotNull(pc, "no parts shown at once");
        return pc;
    }

    @Test
    void undoAndRedoOfACutShowThePartsCutBeforeWithoutCuttingAgain() {
        PartedCharacter first = partsOn();
        short[] firstLabels = model.parts().map().labels().clone();
        int head = model.parts().map().groups().partOf(model.rig().indexOf("head"));
        double x = model.parts().map().groups().joint(head)[0];
        float y = BodyPartsSessionTest.belowHead(model.parts(), head) + 6;
        assertTrue(model.parts().cut(new float[]{(float) x - 15, y, (float) x + 15, y}, 12));
        thread.awaitParts(model);
        PartedCharacter second = model.parts().shown();
        assertNotSame(first, second, "the cut is cut into the character");
        short[] secondLabels = model.parts().map().labels().clone();
        int cuts = model.parts().cutsMade(), maps = model.parts().mapsMade();

        model.undo();
        PartedCharacter undone = shownAtOnce();
        assertSame(first, undone, "the parts cut before the cut");
        assertSame(first.layers(), undone.layers());
        assertArrayEquals(firstLabels, model.parts().map().labels(), "the same part map");
        model.redo();
        assertSame(second, shownAtOnce());
        assertArrayEquals(secondLabels, model.parts().map().labels());
        model.undo();
        model.redo();
        assertSame(second, shownAtOnce());
        assertEquals(cuts, model.parts().cutsMade(), "parted characters cut");
        assertEquals(maps, model.parts().mapsMade(), "automatic maps computed");
    }

    @Test
    void undoAndRedoOfABrushStrokeAndOfThePartsSettingCutNothingAgain() {
        PartedCharacter first = partsOn();
        model.setMode(Mode.FIT);
        int head = model.parts().map().groups().partOf(model.rig().indexOf("head"));
        model.parts().beginBrush(head);
        model.parts().brushDab(200, 150, 8);
        model.parts().endBrush();
        model.setMode(Mode.POSE);
        thread.awaitParts(model);
        PartedCharacter brushed = model.parts().shown();
        assertNotSame(first, brushed);
        assertEquals(head, model.parts().partAt(200, 150));
        int cuts = model.parts().cutsMade(), maps = model.parts().mapsMade();

        model.undo();
        assertSame(first, shownAtOnce());
        assertTrue(model.parts().partAt(200, 150) != head, "the stroke taken back from the map");
        model.redo();
        assertSame(brushed, shownAtOnce());
        model.parts().setOn(false);
        assertEquals(null, model.parts().shown());
        model.undo(); // parts on again
        assertSame(brushed, shownAtOnce());
        model.redo();
        model.undo();
        assertSame(brushed, shownAtOnce());
        assertEquals(cuts, model.parts().cutsMade(), "parted characters cut");
        assertEquals(maps, model.parts().mapsMade(), "automatic maps computed");
    }

    @Test
    void undoAndRedoOfAWeightStrokeShowThePartsCutBeforeWithoutCuttingAgain() {
        PartedCharacter first = partsOn();
        int lower = model.rig().indexOf("lower_arm_r");
        float[] seg = model.display().segments();
        model.gestures().beginPaint(lower, org.posegen.skinning.WeightBrush.Mode.ADD);
        assertTrue(model.gestures().paintDab(seg[4 * lower + 2], seg[4 * lower + 3], 25, 0.9));
        model.gestures().endPaint();
        thread.awaitBinding(model);
        thread.awaitParts(model);
        PartedCharacter painted = model.parts().shown();
        assertNotNull(painted);
        assertNotSame(first, painted, "the painted weights are cut into the parts");
        int cuts = model.parts().cutsMade(), maps = model.parts().mapsMade();

        model.undo();
        thread.awaitBinding(model);
        assertSame(first, shownAtOnce(), "the parts of the weights before the stroke");
        model.redo();
        thread.awaitBinding(model);
        assertSame(painted, shownAtOnce());
        assertEquals(cuts, model.parts().cutsMade(), "parted characters cut");
        assertEquals(maps, model.parts().mapsMade(), "automatic maps computed");
    }
}
