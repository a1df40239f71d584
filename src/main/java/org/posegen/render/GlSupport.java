package org.posegen.render;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLException;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;

import java.util.Locale;

/**
 * Finds the OpenGL profile Posegen renders with and tells whether OpenGL can be used at all.
 *
 * <p>Posegen needs OpenGL 3.2 or newer: shaders in GLSL {@value #GLSL_VERSION}, vertex array
 * objects, buffer objects and framebuffer objects, and no fixed-function calls. The core profile
 * ({@link GLProfile#GL3}) is preferred because every driver with 3.2 or newer offers it, macOS
 * included (its compatibility profile stops at 2.1) and old Mesa versions too (whose compatibility
 * profile stopped at 3.0); a 3.2+ compatibility profile ({@link GLProfile#GL3bc}) is the fallback.
 * The same profile serves the editor's {@code GLJPanel} and {@link OffscreenRenderer}.
 *
 * <p>The first call of {@link #isAvailable()}, {@link #unavailableReason()} or {@link #profile()}
 * initialises JOGL and creates and destroys one 1x1 offscreen context to prove the profile works;
 * this takes about a second under Xvfb. The answer is cached for the life of the JVM. All methods
 * are thread-safe.
 */
public final class GlSupport {
    /** The GLSL version every Posegen shader declares. */
    public static final String GLSL_VERSION = "150";
    /** Lowest OpenGL major version Posegen accepts. */
    public static final int MIN_MAJOR = 3;
    /** Lowest OpenGL minor version Posegen accepts together with {@link #MIN_MAJOR}. */
    public static final int MIN_MINOR = 2;

    private static final Object LOCK = new Object();
    private static boolean probed;
    private static GLProfile profile;
    private static String reason;
    private static String description;

    private GlSupport() {
    }

    /** True if an OpenGL {@value #MIN_MAJOR}.{@value #MIN_MINOR}+ context can be created; never throws. */
    public static boolean isAvailable() {
        probe();
        synchronized (LOCK) {
            return profile != null;
        }
    }

    /** Why OpenGL cannot be used (one line, for a message or a skipped test), or null if it can. */
    public static String unavailableReason() {
        probe();
        synchronized (LOCK) {
            return reason;
        }
    }

    /**
     * The profile to create contexts with (core GL3 where possible).
     *
     * @throws IllegalStateException with {@link #unavailableReason()} if OpenGL is not available
     */
    public static GLProfile profile() {
        probe();
        synchronized (LOCK) {
            if (profile == null) {
                throw new IllegalStateException("OpenGL is not available: " + reason);
            }
            return profile;
        }
    }

    /**
     * What the probe context reported, e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)", or
     * null if OpenGL is not available.
     */
    public static String description() {
        probe();
        synchronized (LOCK) {
            return description;
        }
    }

    /**
     * Capabilities for an offscreen (FBO) drawable of {@link #profile()}: 8 bits per RGBA channel,
     * no depth, stencil or multisampling, single-buffered.
     */
    public static GLCapabilities offscreenCapabilities() {
        GLCapabilities caps = new GLCapabilities(profile());
        caps.setOnscreen(false);
        caps.setFBO(true);
        caps.setPBuffer(false);
        caps.setDoubleBuffered(false);
        caps.setRedBits(8);
        caps.setGreenBits(8);
        caps.setBlueBits(8);
        caps.setAlphaBits(8);
        caps.setDepthBits(0);
        caps.setStencilBits(0);
        caps.setSampleBuffers(false);
        return caps;
    }

    /**
     * Throws if OpenGL has recorded errors; drains the error queue (at most 16 entries).
     *
     * @param where what was just done, for the message ("SceneRenderer.init: link program")
     * @throws GLException naming every pending error and {@code where}
     */
    public static void checkError(GL gl, String where) {
        int error = gl.glGetError();
        if (error == GL.GL_NO_ERROR) {
            return;
        }
        StringBuilder names = new StringBuilder(errorName(error));
        for (int i = 0; i < 15; i++) {
            error = gl.glGetError();
            if (error == GL.GL_NO_ERROR) {
                break;
            }
            names.append(", ").append(errorName(error));
        }
        throw new GLException("OpenGL error " + names + " at " + where);
    }

    /** The symbolic name of a {@code glGetError} code, e.g. "GL_INVALID_ENUM (0x500)". */
    public static String errorName(int error) {
        String name = switch (error) {
            case GL.GL_INVALID_ENUM -> "GL_INVALID_ENUM";
            case GL.GL_INVALID_VALUE -> "GL_INVALID_VALUE";
            case GL.GL_INVALID_OPERATION -> "GL_INVALID_OPERATION";
            case GL.GL_INVALID_FRAMEBUFFER_OPERATION -> "GL_INVALID_FRAMEBUFFER_OPERATION";
            case GL.GL_OUT_OF_MEMORY -> "GL_OUT_OF_MEMORY";
            case 0x0503 -> "GL_STACK_OVERFLOW";
            case 0x0504 -> "GL_STACK_UNDERFLOW";
            default -> "error";
        };
        return name + " (0x" + Integer.toHexString(error) + ")";
    }

    /**
     * Why a windowing system is missing, judged from the OS name and the DISPLAY variable, or null
     * if there may be one. On X11 systems JOGL cannot create any context, not even an offscreen
     * one, without an X display; asking it anyway prints stack traces, so we answer first.
     */
    static String displayProblem(String osName, String display) {
        String os = osName == null ? "" : osName.toLowerCase(Locale.ROOT);
        boolean usesX11 = !os.startsWith("windows") && !os.startsWith("mac") && !os.contains("darwin")
                && !os.contains("android");
        if (usesX11 && (display == null || display.isBlank())) {
            return "no X display: the DISPLAY environment variable is not set";
        }
        return null;
    }

    /** Start-up attempts before OpenGL is given up: opening JOGL's second X connection can fail now and then on a busy X server. */
    static final int ATTEMPTS = 3;

    private static void probe() {
        synchronized (LOCK) {
            if (probed) {
                return;
            }
            probed = true;
            reason = displayProblem(System.getProperty("os.name"), System.getenv("DISPLAY"));
            if (reason != null) {
                return;
            }
            java.io.PrintStream err = System.err;
            java.io.ByteArrayOutputStream said = new java.io.ByteArrayOutputStream();
            System.setErr(new java.io.PrintStream(said, true)); // JOGL prints "handled" exceptions of its own
            try {
                for (int attempt = 1; attempt <= ATTEMPTS; attempt++) {
                    if (attempt > 1) {
                        retryPause(attempt);
                    }
                    if (probeOnce()) {
                        return;
                    }
                    if (!reason.startsWith("OpenGL initialisation failed")) {
                        return; // a real answer (too old a version), not a start-up failure: no retry
                    }
                }
                reason = "OpenGL did not start on display " + System.getenv("DISPLAY") + " (" + reason + ")";
            } finally {
                System.setErr(err);
            }
        }
    }

    /** Undoes a failed JOGL start-up and waits a little before the next attempt. */
    private static void retryPause(int attempt) {
        try {
            GLProfile.shutdown();
        } catch (Throwable ignored) { // a start-up that failed half-way may not shut down cleanly
        }
        try {
            Thread.sleep(150L * attempt);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** One attempt: true with {@link #profile} set, false with {@link #reason} set. */
    private static boolean probeOnce() {
        profile = null;
        description = null;
        try {
            GLProfile.initSingleton();
            GLProfile chosen = null;
            for (String name : new String[] {GLProfile.GL3, GLProfile.GL3bc}) {
                if (GLProfile.isAvailable(name)) {
                    chosen = GLProfile.get(name);
                    break;
                }
            }
            if (chosen == null) {
                GLProfile max = GLProfile.getMaximum(true);
                if (max == null || max.getName().equals(GLProfile.GL2) || max.getName().startsWith("GLES")) {
                    reason = "OpenGL " + MIN_MAJOR + "." + MIN_MINOR + " or newer is needed, the best profile here is "
                            + (max == null ? "none" : max.getName());
                    return false;
                }
                reason = "OpenGL initialisation failed: no OpenGL profile on the display";
                return false;
            }
            String tried = tryContext(chosen);
            if (tried.startsWith("!")) {
                reason = tried.substring(1);
                return false;
            }
            profile = chosen;
            description = tried;
            reason = null;
            return true;
        } catch (Throwable t) { // UnsatisfiedLinkError, NativeWindowException, GLException, ...
            reason = "OpenGL initialisation failed: " + shortReason(t);
            return false;
        }
    }

    /** A throwable's message cut before JOGL's device dump ("... not available on device X11GraphicsDevice[...]"). */
    static String shortReason(Throwable t) {
        String m = t.getMessage() == null ? t.getClass().getSimpleName() : t.getMessage();
        m = m.lines().findFirst().orElse("").strip();
        int device = m.indexOf(" on device ");
        if (device > 0) {
            m = m.substring(0, device);
        }
        return m.length() > 160 ? m.substring(0, 157) + "..." : m;
    }

    /** Creates a 1x1 offscreen context; returns its description, or "!" + the reason it is unusable. */
    private static String tryContext(GLProfile chosen) {
        GLCapabilities caps = new GLCapabilities(chosen);
        caps.setOnscreen(false);
        caps.setFBO(true);
        caps.setAlphaBits(8);
        GLOffscreenAutoDrawable drawable = GLDrawableFactory.getFactory(chosen)
                .createOffscreenAutoDrawable(null, caps, null, 1, 1);
        GLContext previous = GLContext.getCurrent(); // making ours current releases it; restored below
        try {
            drawable.display(); // creates the context
            GLContext context = drawable.getContext();
            if (context == null || context.makeCurrent() == GLContext.CONTEXT_NOT_CURRENT) {
                return "!could not make an OpenGL " + chosen.getName() + " context current";
            }
            try {
                GL gl = context.getGL();
                com.jogamp.common.util.VersionNumber version = context.getGLVersionNumber();
                boolean versionOk = version.getMajor() > MIN_MAJOR
                        || version.getMajor() == MIN_MAJOR && version.getMinor() >= MIN_MINOR;
                if (!versionOk || !gl.isGL3()) {
                    return "!OpenGL " + MIN_MAJOR + "." + MIN_MINOR + " or newer is needed, got "
                            + context.getGLVersion();
                }
                return gl.glGetString(GL.GL_VERSION) + ", " + gl.glGetString(GL.GL_RENDERER)
                        + " (JOGL profile " + chosen.getName() + ")";
            } finally {
                context.release();
            }
        } finally {
            drawable.destroy();
            if (previous != null) {
                previous.makeCurrent();
            }
        }
    }
}
