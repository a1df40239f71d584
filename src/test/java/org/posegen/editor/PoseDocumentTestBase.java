package org.posegen.editor;

import java.nio.file.Path;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.io.TempDir;

/** Fixture of the tests that work on the test biped's document, opened in pose mode and closed after each test. */
abstract class PoseDocumentTestBase {
    @TempDir
    Path dir;
    final ModelThread thread = new ModelThread();
    EditorModel model;

    @BeforeEach
    void open() throws Exception {
        model = TestDocuments.model(thread, dir, Mode.POSE);
    }

    @AfterEach
    void close() {
        model.close();
    }
}
