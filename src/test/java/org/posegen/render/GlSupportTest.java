package org.posegen.render;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLException;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import org.junit.jupiter.api.Test;
import org.posegen.testutil.GlTestSupport;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class GlSupportTest {
    @Test
    void availabilityAndReasonAgreeWithoutThrowing() {
        boolean available = assertDoesNotThrow(GlSupport::isAvailable);
        String reason = GlSupport.unavailableReason();
        if (available) {
            assertNull(reason);
            assertNotNull(GlSupport.description());
        } else {
            assertNotNull(reason);
            assertTrue(!reason.isBlank());
            IllegalStateException e = assertThrows(IllegalStateException.class, GlSupport::profile);
            assertTrue(e.getMessage().contains(reason), e.getMessage());
        }
    }

    @Test
    void missingX11DisplayIsReportedBeforeAskingJogl() {
        assertNotNull(GlSupport.displayProblem("Linux", null));
        assertNotNull(GlSupport.displayProblem("Linux", " "));
        assertTrue(GlSupport.displayProblem("FreeBSD", "").contains("DISPLAY"));
        assertNull(GlSupport.displayProblem("Linux", ":99"));
        assertNull(GlSupport.displayProblem("Windows 11", null));
        assertNull(GlSupport.displayProblem("Mac OS X", null));
    }

    @Test
    void aStartUpFailureIsSaidShortlyWithoutJoglsDeviceDump() {
        String m = GlSupport.shortReason(new com.jogamp.opengl.GLException("Profiles [GL4bc, GL4, GL3bc, GL3] not available"
                + " on device X11GraphicsDevice[type .x11, connection :95, unitID 0, handle 0x0, owner false, "
                + "ResourceToolkitLock[obj 0x4a8355dd, isOwner false, <3c1e3314, 1b7e0c4c>[count 0, qsz 0, owner <NULL>]]]"));
        assertEquals("Profiles [GL4bc, GL4, GL3bc, GL3] not available", m);
        String longOne = GlSupport.shortReason(new IllegalStateException("x".repeat(400) + "\nsecond line"));
        assertEquals(160, longOne.length(), "cut to 160 characters");
        assertTrue(longOne.endsWith("..."));
        assertEquals("UnsatisfiedLinkError", GlSupport.shortReason(new UnsatisfiedLinkError()));
    }

    @Test
    void errorNamesAreSymbolic() {
        assertEquals("GL_INVALID_ENUM (0x500)", GlSupport.errorName(GL.GL_INVALID_ENUM));
        assertEquals("GL_OUT_OF_MEMORY (0x505)", GlSupport.errorName(GL.GL_OUT_OF_MEMORY));
        assertEquals("error (0x1234)", GlSupport.errorName(0x1234));
    }

    @Test
    void profileIsProgrammableGl32OrNewer() {
        GlTestSupport.assumeGl();
        assertTrue(GlSupport.profile().isGL3(), GlSupport.profile().toString());
        assertTrue(GlSupport.description().contains("JOGL profile GL3"), GlSupport.description());
        GLOffscreenAutoDrawable drawable = GLDrawableFactory.getFactory(GlSupport.profile())
                .createOffscreenAutoDrawable(null, GlSupport.offscreenCapabilities(), null, 4, 4);
        try {
            drawable.display();
            GLContext context = drawable.getContext();
            assertNotEquals(GLContext.CONTEXT_NOT_CURRENT, context.makeCurrent());
            try {
                assertTrue(context.getGLVersionNumber().compareTo(GLContext.Version3_2) >= 0, context.getGLVersion());
                assertTrue(drawable.getChosenGLCapabilities().getAlphaBits() >= 8, "offscreen caps keep alpha");
            } finally {
                context.release();
            }
        } finally {
            drawable.destroy();
        }
    }

    @Test
    void checkErrorNamesTheErrorAndWhereAndDrainsTheQueue() {
        GlTestSupport.assumeGl();
        GLOffscreenAutoDrawable drawable = GLDrawableFactory.getFactory(GlSupport.profile())
                .createOffscreenAutoDrawable(null, GlSupport.offscreenCapabilities(), null, 4, 4);
        try {
            drawable.display();
            GLContext context = drawable.getContext();
            context.makeCurrent();
            try {
                GL gl = context.getGL();
                GlSupport.checkError(gl, "clean start");
                gl.glEnable(0x1234); // not a capability: GL_INVALID_ENUM
                GLException e = assertThrows(GLException.class, () -> GlSupport.checkError(gl, "enabling nonsense"));
                assertTrue(e.getMessage().contains("GL_INVALID_ENUM"), e.getMessage());
                assertTrue(e.getMessage().contains("enabling nonsense"), e.getMessage());
                assertDoesNotThrow(() -> GlSupport.checkError(gl, "after the error was reported"));
            } finally {
                context.release();
            }
        } finally {
            drawable.destroy();
        }
    }
}
