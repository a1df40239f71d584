package org.posegen.editor.ui;

import org.junit.jupiter.api.BeforeEach;

/**
 * A GUI test class on the shared default window whose questions are answered by the test: before each
 * test the window asks {@link GuiDriver#prompts}, which forget what earlier tests queued and recorded.
 */
abstract class ScriptedWindowGuiTest extends DefaultWindowGuiTest {
    @BeforeEach
    final void scripted() {
        GuiDriver.on(() -> gui.window.setPrompts(gui.prompts));
        gui.prompts.reset();
    }
}
