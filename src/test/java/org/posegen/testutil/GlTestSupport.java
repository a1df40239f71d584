package org.posegen.testutil;

import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;
import org.posegen.render.GlSupport;

/** Shared guard for tests that need OpenGL. */
public final class GlTestSupport {
    /** Environment variable that turns a missing OpenGL into a test failure instead of a skip. */
    public static final String REQUIRE_GL_ENV = "POSEGEN_REQUIRE_GL";

    private GlTestSupport() {
    }

    /**
     * Call first in a GL test, or in {@code @BeforeEach}: returns if OpenGL is available; otherwise
     * fails the test when {@code POSEGEN_REQUIRE_GL=1}, and skips it with the reason if not.
     * Prefer {@code @BeforeEach} to {@code @BeforeAll}: Surefire reports a class whose
     * {@code @BeforeAll} was skipped as "Tests run: 0" rather than as skipped tests. Share an
     * expensive GL object across a class by creating it lazily after this call.
     */
    public static void assumeGl() {
        if (GlSupport.isAvailable()) {
            return;
        }
        String reason = GlSupport.unavailableReason();
        if ("1".equals(System.getenv(REQUIRE_GL_ENV))) {
            Assertions.fail("OpenGL is required (" + REQUIRE_GL_ENV + "=1) but not available: " + reason);
        }
        Assumptions.assumeTrue(false, "No OpenGL display available (" + reason
                + "); run under xvfb-run or set " + REQUIRE_GL_ENV + "=1 to make this a failure");
    }
}
