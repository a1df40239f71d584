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

    /**
     * The current framebuffer's {@code w x h} pixels from the bottom-left corner as straight-alpha
     * ARGB, row by row from the top (the target holds premultiplied colour; transparent stays 0).
     */
    public static int[] readStraightArgb(com.jogamp.opengl.GL gl, int w, int h) {
        java.nio.ByteBuffer buf = com.jogamp.common.nio.Buffers.newDirectByteBuffer(w * h * 4);
        gl.glPixelStorei(com.jogamp.opengl.GL.GL_PACK_ALIGNMENT, 1);
        gl.glReadPixels(0, 0, w, h, com.jogamp.opengl.GL.GL_RGBA, com.jogamp.opengl.GL.GL_UNSIGNED_BYTE, buf);
        gl.glPixelStorei(com.jogamp.opengl.GL.GL_PACK_ALIGNMENT, 4);
        int[] argb = new int[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = ((h - 1 - y) * w + x) * 4;
                int a = buf.get(i + 3) & 0xFF;
                if (a > 0) {
                    argb[y * w + x] = a << 24 | straight(buf.get(i), a) << 16 | straight(buf.get(i + 1), a) << 8 | straight(buf.get(i + 2), a);
                }
            }
        }
        return argb;
    }

    private static int straight(byte channel, int alpha) {
        return Math.min(255, ((channel & 0xFF) * 255 + alpha / 2) / alpha);
    }
}
