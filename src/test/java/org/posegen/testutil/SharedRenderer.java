package org.posegen.testutil;

import org.junit.jupiter.api.extension.AfterAllCallback;
import org.junit.jupiter.api.extension.BeforeEachCallback;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.posegen.render.OffscreenRenderer;

/**
 * One offscreen renderer shared by a test class's GL tests: before each test it checks for OpenGL
 * ({@link GlTestSupport#assumeGl}: a skip, or a failure under {@code POSEGEN_REQUIRE_GL=1}) and makes
 * the renderer the first time; after the class it closes it. Register it in a static field with
 * {@code @RegisterExtension}; tests run on one thread.
 */
public final class SharedRenderer implements BeforeEachCallback, AfterAllCallback {
    private OffscreenRenderer renderer;

    @Override
    public void beforeEach(ExtensionContext context) {
        GlTestSupport.assumeGl();
        if (renderer == null) {
            renderer = new OffscreenRenderer();
        }
    }

    @Override
    public void afterAll(ExtensionContext context) {
        if (renderer != null) {
            renderer.close();
            renderer = null;
        }
    }

    /** The renderer (made before each test). */
    public OffscreenRenderer get() {
        return renderer;
    }
}
