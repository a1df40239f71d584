package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;
import org.posegen.editor.document.Mode;

/**
 * Body parts in the real window: Skinning ▸ Body Parts and View ▸ Tint Body Parts from the menu
 * table, the parts drawn as layers (the view's pixels in the parts' tint), a part brush stroke with
 * the real mouse, and undo of each.
 */
class BodyPartsGuiTest extends DefaultWindowGuiTest {
    /** The view's pixel at picture point (x, y), as drawn on the screen. */
    private int shown(double x, double y) {
        gui.idle();
        Point p = gui.screenOf(x, y);
        BufferedImage img = gui.robot.createScreenCapture(new java.awt.Rectangle(p.x, p.y, 1, 1));
        return img.getRGB(0, 0) & 0xFFFFFF;
    }

    private int part(double x, double y) {
        return GuiDriver.get(() -> gui.model().parts().partAt(x, y));
    }

    @Test
    void toggleTintPaintAStrokeAndUndoEach() {
        gui.perform("pose.rest");
        int plain = shown(320, 300);
        gui.perform("skin.parts");
        assertTrue(GuiDriver.get(() -> gui.model().parts().on()));
        assertTrue(GuiDriver.get(() -> gui.window.actions().get("skin.parts").isSelected()));
        gui.waitFor("the parts are cut and drawn", () -> gui.model().parts().shown() != null, 20_000);
        assertEquals("Undo Body parts on", GuiDriver.get(() -> gui.model().undoName()));
        gui.perform("view.tintParts");
        int tinted = shown(320, 300);
        assertNotEquals(plain, tinted, "the torso is shown in its part's colour");
        gui.screenshot("parts-1-tinted-rest");

        // a stroke with the part brush from the right sleeve into the torso (fit mode, the rest picture)
        gui.perform("tool.partBrush");
        gui.waitFor("the part brush works on the rest picture", () -> gui.model().mode() == Mode.FIT, 5_000);
        int arm = GuiDriver.get(() -> gui.model().parts().map().groups().partOf(gui.model().rig().indexOf("upper_arm_l")));
        double[] a = GuiDriver.get(() -> gui.model().parts().map().groups().joint(arm));
        double sx = a[0] - 25, sy = a[1] + 3; // inside the upper arm (it reaches out to the picture's left), near its shoulder
        double tx = (a[0] + 320) / 2, ty = a[1] + 30; // the torso, between the shoulder and the middle
        assertEquals(arm, part(sx, sy));
        int torso = part(tx, ty);
        assertNotEquals(arm, torso);
        int beforeStroke = shown(tx, ty);
        gui.drag(gui.screenOf(sx, sy), gui.screenOf(tx, ty), 12);
        gui.waitFor("the stroke is one edit", () -> gui.model().undoName().startsWith("Undo Move pixels to "), 10_000);
        assertEquals(arm, part(tx, ty), "the torso under the stroke's end went to the arm");
        assertNotEquals(beforeStroke, shown(tx, ty), "shown in the arm's tint now");
        gui.screenshot("parts-2-after-stroke");
        gui.perform("edit.undo");
        assertEquals(torso, part(tx, ty), "undo takes the stroke back");
        assertNull(GuiDriver.get(() -> gui.model().document().partLabels(gui.model().document().partKey())));
        gui.perform("edit.undo");
        assertFalse(GuiDriver.get(() -> gui.model().parts().on()), "then the parts setting");
        assertFalse(GuiDriver.get(() -> gui.window.actions().get("skin.parts").isSelected()), "the menu item follows the undo");
    }
}
