package org.posegen.editor.ui;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.TestInstance;
import org.posegen.editor.document.Mode;

/**
 * A GUI test class whose tests share one editor window on the default character, posing: the
 * window opens before the first test and closes after the last; each test is skipped with the reason
 * (or fails under {@code POSEGEN_REQUIRE_GL=1}) when there is no display or OpenGL.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
abstract class DefaultWindowGuiTest {
    /** The window and its driver; null when no display is there. */
    protected GuiDriver gui;

    @BeforeAll
    final void openWindow() {
        if (GuiDriver.available()) {
            gui = GuiDriver.open(EditorApp::defaultDocument, Mode.POSE);
        }
    }

    @AfterAll
    final void closeWindow() {
        if (gui != null) {
            gui.close();
        }
    }

    @BeforeEach
    final void requireWindow() {
        GuiDriver.requireDisplay();
    }
}
