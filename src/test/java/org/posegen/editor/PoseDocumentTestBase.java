package org.posegen.editor;

import org.posegen.editor.document.Mode;
import java.nio.file.Path;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.io.TempDir;

/**
 * Fixture of the tests that work on the test biped's document, opened in pose mode (or the mode a test
 * class names in {@link #startMode()}) and closed after each test.
 */
abstract class PoseDocumentTestBase {
    @TempDir
    Path dir;
    final ModelThread thread = new ModelThread();
    EditorSession model;

    @BeforeEach
    void open() throws Exception {
        model = TestDocuments.model(thread, dir, startMode());
    }

    /** The mode the document opens in. */
    Mode startMode() {
        return Mode.POSE;
    }

    @AfterEach
    void close() {
        model.close();
    }
}
