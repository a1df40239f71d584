package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.awt.event.KeyEvent;

import javax.swing.JTextField;

import org.junit.jupiter.api.Test;
import org.posegen.editor.tools.Tool;

/**
 * Typing into a text field of the window (the bone's name) types letters: the one-letter keys of
 * the tools and views (A, X, W, T, K, ...) do not fire while a text field has the focus.
 */
class TypingGuiTest extends DefaultWindowGuiTest {

    @Test
    void lettersTypedIntoTheBoneNameGoIntoTheNameNotToTheTools() {
        GuiDriver.on(() -> gui.window.commands().selectBone(0));
        gui.idle();
        JTextField name = (JTextField) GuiDriver.get(() -> EditorWindow.findByName(gui.window.bonePanel(), "bone.name"));
        Tool before = GuiDriver.get(() -> gui.window.view().tool());
        boolean wire = GuiDriver.get(() -> gui.window.action("view.wireframe").isSelected());
        boolean tint = GuiDriver.get(() -> gui.window.action("view.tintParts").isSelected());
        boolean partBrush = GuiDriver.get(() -> gui.window.action("tool.partBrush").isSelected());
        int keys = GuiDriver.get(() -> gui.model().document().timeline().keyCount());
        gui.click(name);
        GuiDriver.on(name::selectAll);
        gui.waitFor("the name field has the focus", name::isFocusOwner, 5_000);
        for (int k : new int[] {KeyEvent.VK_A, KeyEvent.VK_X, KeyEvent.VK_W, KeyEvent.VK_T, KeyEvent.VK_K}) {
            gui.key(k);
        }
        assertEquals("axwtk", GuiDriver.get(name::getText), "the letters went into the field");
        assertSame(before, GuiDriver.get(() -> gui.window.view().tool()), "no tool was chosen by a letter");
        assertEquals(wire, GuiDriver.get(() -> gui.window.action("view.wireframe").isSelected()), "W did not toggle the wireframe");
        assertEquals(tint, GuiDriver.get(() -> gui.window.action("view.tintParts").isSelected()), "T did not toggle the tint");
        assertEquals(partBrush, GuiDriver.get(() -> gui.window.action("tool.partBrush").isSelected()), "the part brush's menu item stayed as it was");
        assertEquals(keys, GuiDriver.get(() -> gui.model().document().timeline().keyCount()), "K added no key to the clip");
        gui.key(KeyEvent.VK_ESCAPE);
    }
}
