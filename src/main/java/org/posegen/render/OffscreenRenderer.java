package org.posegen.render;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLException;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import org.posegen.mesh.CanvasMesh;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.nio.ByteBuffer;

/**
 * Renders a canvas mesh and its picture into a {@link BufferedImage} without a window, for export
 * and tests. Owns one offscreen OpenGL context (a 1x1 {@link GLOffscreenAutoDrawable}) and its own
 * RGBA8 framebuffer object sized to the output, which is kept for as long as the output size
 * stays the same; the picture texture is uploaded again only when a different picture object is
 * passed; the mesh buffers are rebuilt only when a different mesh object is passed. Rendering 100
 * frames of an animation therefore costs 100 position uploads, draws and readbacks.
 *
 * <p>The output is {@link BufferedImage#TYPE_INT_ARGB}, straight alpha, transparent where nothing
 * was drawn. Picture pixel (0, 0) maps to the output's top-left; the output is
 * {@code round(pictureWidth * scale) x round(pictureHeight * scale)}. At scale 1 with rest positions
 * the picture comes back pixel for pixel (up to premultiply rounding where alpha is low).
 *
 * <p>Threads: every public method may be called from any thread. Each call holds this object's
 * monitor and makes the renderer's context current on the calling thread for its duration, then
 * releases it; a context that was current on the calling thread before is made current again
 * afterwards. Calls from several threads are serialised, not parallel.
 */
public final class OffscreenRenderer implements AutoCloseable {
    private final GLOffscreenAutoDrawable drawable;
    private final GLContext context;
    private final SceneRenderer scene = new SceneRenderer();
    private final RenderStyle pictureOnly = new RenderStyle();
    private final int[] scratch = new int[2];
    private final int maxOutputSize;
    private int framebuffer;
    private int colorRenderbuffer;
    private int targetWidth;
    private int targetHeight;
    private ByteBuffer readback;
    private CanvasMesh currentMesh;
    private int currentVertexCount = -1;
    private int currentTriangleCount = -1;
    private BufferedImage currentPicture;
    private int currentPictureX = -1; // -1: the whole picture
    private int currentPictureY;
    private int[] triangleOrder;
    private boolean triangleOrderDirty;
    private boolean closed;

    /**
     * Creates the offscreen context, compiles the shaders and creates the framebuffer object.
     *
     * @throws IllegalStateException with {@link GlSupport#unavailableReason()} if there is no OpenGL
     * @throws GLException if context creation or shader compilation fails
     */
    public OffscreenRenderer() {
        drawable = GLDrawableFactory.getFactory(GlSupport.profile())
                .createOffscreenAutoDrawable(null, GlSupport.offscreenCapabilities(), null, 1, 1);
        try {
            drawable.display(); // realises the drawable and creates its context
            context = drawable.getContext();
            if (context == null) {
                throw new GLException("offscreen drawable has no OpenGL context");
            }
            GLContext previous = makeCurrent();
            try {
                GL3 gl = context.getGL().getGL3();
                scene.init(gl);
                gl.glGetIntegerv(GL3.GL_MAX_RENDERBUFFER_SIZE, scratch, 0);
                int max = scratch[0];
                gl.glGetIntegerv(GL.GL_MAX_VIEWPORT_DIMS, scratch, 0);
                maxOutputSize = Math.min(max, Math.min(scratch[0], scratch[1]));
                gl.glGenFramebuffers(1, scratch, 0);
                framebuffer = scratch[0];
                gl.glGenRenderbuffers(1, scratch, 0);
                colorRenderbuffer = scratch[0];
                GlSupport.checkError(gl, "OffscreenRenderer: create framebuffer");
            } finally {
                release(previous);
            }
        } catch (RuntimeException | Error e) {
            drawable.destroy();
            throw e;
        }
    }

    /** Largest output width or height this context can render. */
    public int maxOutputSize() {
        return maxOutputSize;
    }

    /** What the renderer's context reports, e.g. "4.5 (Core Profile) Mesa 22.3.6". */
    public String glVersion() {
        return context.getGLVersion();
    }

    /**
     * Draw triangles in this order from the next render on (see
     * {@link SceneRenderer#setTriangleOrder}); copied, and checked against the mesh by that
     * render, which throws {@link IllegalArgumentException} for an invalid order and keeps the
     * previous one. Null restores mesh order. Once applied, the order lasts until a different mesh
     * object is rendered, which resets it to mesh order.
     */
    public synchronized void setTriangleOrder(int[] order) {
        requireOpen();
        triangleOrder = order == null ? null : order.clone();
        triangleOrderDirty = true;
    }

    /** {@link #render(CanvasMesh, BufferedImage, RenderStyle, double) render} at scale 1. */
    public BufferedImage render(CanvasMesh mesh, BufferedImage picture, RenderStyle style) {
        return render(mesh, picture, style, 1.0);
    }

    /**
     * Renders the mesh at its {@link CanvasMesh#restPositions() rest positions} into a new image.
     *
     * @param picture the texture, or null to draw no picture; normally the mesh's picture
     * @param style   what to draw, or null for the picture only
     * @param scale   output pixels per picture pixel, positive
     * @return a new TYPE_INT_ARGB image, straight alpha, owned by the caller
     */
    public BufferedImage render(CanvasMesh mesh, BufferedImage picture, RenderStyle style, double scale) {
        return render(mesh, null, picture, style, scale, null);
    }

    /** Renders the mesh at {@code positions} (x y per vertex, a deformed pose) at scale 1. */
    public BufferedImage render(CanvasMesh mesh, float[] positions, BufferedImage picture, RenderStyle style) {
        return render(mesh, positions, picture, style, 1.0, null);
    }

    /**
     * Like {@link #render(CanvasMesh, BufferedImage, RenderStyle, double)}, but writes into
     * {@code reuse} when it is a TYPE_INT_ARGB image of the output size, which saves an
     * allocation per frame; otherwise a new image is returned.
     */
    public BufferedImage render(CanvasMesh mesh, BufferedImage picture, RenderStyle style,
                                double scale, BufferedImage reuse) {
        return render(mesh, null, picture, style, scale, reuse);
    }

    /**
     * Renders the mesh with its vertices at {@code positions} (x y per vertex in picture pixels,
     * {@code 2 * vertexCount()} floats, e.g. a character's deformed positions; null for the rest
     * positions), writing into {@code reuse} when it fits (see above).
     */
    public BufferedImage render(CanvasMesh mesh, float[] positions, BufferedImage picture, RenderStyle style,
                                double scale, BufferedImage reuse) {
        if (mesh == null) {
            throw new IllegalArgumentException("mesh must not be null");
        }
        return render(mesh, positions, picture, style, scale, 0, 0, mesh.pictureWidth(), mesh.pictureHeight(), reuse);
    }

    /**
     * Renders the part of picture space from ({@code viewX}, {@code viewY}) of {@code viewWidth} x
     * {@code viewHeight} picture pixels, which may reach beyond the picture (a posed character
     * leaving it), into a {@code round(viewWidth * scale) x round(viewHeight * scale)} image; the
     * view's top-left corner is the output's. Otherwise as
     * {@link #render(CanvasMesh, float[], BufferedImage, RenderStyle, double, BufferedImage)}.
     */
    public BufferedImage render(CanvasMesh mesh, float[] positions, BufferedImage picture, RenderStyle style,
                                double scale, double viewX, double viewY, double viewWidth,
                                double viewHeight, BufferedImage reuse) {
        return render(mesh, positions, picture, -1, 0, style, scale, viewX, viewY, viewWidth, viewHeight, reuse);
    }

    /**
     * Like {@link #render(CanvasMesh, float[], BufferedImage, RenderStyle, double, double, double,
     * double, double, BufferedImage)} with a picture of part of the mesh's picture (a body part's
     * texture cropped to its box), whose pixel (0, 0) is the mesh's picture pixel ({@code pictureX},
     * {@code pictureY}); it renders the pixels the whole picture, transparent around the crop, would.
     * A {@code pictureX} of -1 takes the picture as the whole one.
     */
    public synchronized BufferedImage render(CanvasMesh mesh, float[] positions, BufferedImage picture, int pictureX,
                                             int pictureY, RenderStyle style, double scale, double viewX, double viewY,
                                             double viewWidth, double viewHeight, BufferedImage reuse) {
        requireOpen();
        if (mesh == null) {
            throw new IllegalArgumentException("mesh must not be null");
        }
        if (positions != null && positions.length != 2 * mesh.vertexCount()) {
            throw new IllegalArgumentException("positions have " + positions.length + " floats, the mesh needs "
                    + 2 * mesh.vertexCount());
        }
        if (!(scale > 0) || Double.isInfinite(scale)) {
            throw new IllegalArgumentException("scale must be positive, got " + scale);
        }
        if (!(viewWidth > 0 && viewHeight > 0) || !Double.isFinite(viewX + viewY + viewWidth + viewHeight)) {
            throw new IllegalArgumentException("view must be finite with a positive size, got " + viewWidth + "x" + viewHeight);
        }
        int width = (int) Math.round(viewWidth * scale);
        int height = (int) Math.round(viewHeight * scale);
        if (width < 1 || height < 1 || width > maxOutputSize || height > maxOutputSize) {
            throw new IllegalArgumentException("output of " + width + "x" + height + " pixels (view "
                    + viewWidth + "x" + viewHeight + " at scale " + scale
                    + ") is outside 1.." + maxOutputSize + " pixels per side");
        }
        RenderStyle s = style == null ? pictureOnly : style;
        BufferedImage out = reuse != null && reuse.getType() == BufferedImage.TYPE_INT_ARGB
                && reuse.getWidth() == width && reuse.getHeight() == height
                ? reuse : new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);

        GLContext previous = makeCurrent();
        try {
            GL3 gl = context.getGL().getGL3();
            boolean uploaded = false;
            if (mesh != currentMesh || mesh.vertexCount() != currentVertexCount
                    || mesh.triangleCount() != currentTriangleCount) {
                scene.setMesh(gl, mesh); // at rest
                uploaded = true;
                currentMesh = mesh;
                currentVertexCount = mesh.vertexCount();
                currentTriangleCount = mesh.triangleCount();
                if (!triangleOrderDirty) {
                    triangleOrder = null; // an order applied to the previous mesh does not carry over
                }
            }
            if (positions != null || !uploaded) {
                scene.updatePositions(gl, positions != null ? positions : mesh.restPositions());
            }
            if (triangleOrderDirty) {
                triangleOrderDirty = false; // an invalid order throws here once and is dropped
                scene.setTriangleOrder(gl, triangleOrder);
            }
            if (picture != currentPicture || pictureX != currentPictureX || pictureY != currentPictureY) {
                if (picture != null && pictureX >= 0) {
                    scene.mainLayer().setPicture(gl, picture, pictureX, pictureY, mesh.pictureWidth(), mesh.pictureHeight());
                } else {
                    scene.setPicture(gl, picture);
                }
                currentPicture = picture;
                currentPictureX = pictureX;
                currentPictureY = pictureY;
            }
            bindTarget(gl, width, height);
            gl.glViewport(0, 0, width, height);
            scene.draw(gl, (float) viewX, (float) viewY, (float) viewWidth, (float) viewHeight, s);
            readInto(gl, out);
            gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, context.getDefaultDrawFramebuffer());
            GlSupport.checkError(gl, "OffscreenRenderer.render " + width + "x" + height);
        } finally {
            release(previous);
        }
        return out;
    }

    /**
     * Forgets the uploaded picture, so the next render uploads its picture again even if it is
     * the same object; call it after changing that picture's pixels in place.
     */
    public synchronized void forgetPicture() {
        currentPicture = null;
    }

    /** How many pictures have been uploaded as textures (for tests of the upload cache). */
    synchronized int pictureUploadCount() {
        return scene.pictureUploadCount();
    }

    /** Binds the framebuffer object, resizing its colour renderbuffer if the output size changed. */
    private void bindTarget(GL3 gl, int width, int height) {
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer);
        if (width == targetWidth && height == targetHeight) {
            return;
        }
        gl.glBindRenderbuffer(GL.GL_RENDERBUFFER, colorRenderbuffer);
        gl.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, width, height);
        gl.glBindRenderbuffer(GL.GL_RENDERBUFFER, 0);
        gl.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER,
                colorRenderbuffer);
        int status = gl.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER);
        if (status != GL.GL_FRAMEBUFFER_COMPLETE) {
            targetWidth = targetHeight = 0;
            throw new GLException("framebuffer of " + width + "x" + height + " is incomplete, status 0x"
                    + Integer.toHexString(status));
        }
        GlSupport.checkError(gl, "OffscreenRenderer: resize framebuffer to " + width + "x" + height);
        targetWidth = width;
        targetHeight = height;
    }

    /**
     * Reads the bound framebuffer into {@code out}: rows flipped (GL's first row is the bottom),
     * premultiplied RGBA un-premultiplied into straight ARGB. Sets and restores the pack alignment;
     * reuses the readback buffer.
     */
    private void readInto(GL3 gl, BufferedImage out) {
        int width = out.getWidth();
        int height = out.getHeight();
        int bytes = width * height * 4;
        if (readback == null || readback.capacity() < bytes) {
            readback = Buffers.newDirectByteBuffer(bytes);
        }
        readback.clear();
        gl.glGetIntegerv(GL.GL_PACK_ALIGNMENT, scratch, 0);
        int oldAlignment = scratch[0];
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1);
        gl.glBindBuffer(GL3.GL_PIXEL_PACK_BUFFER, 0);
        gl.glReadBuffer(GL.GL_COLOR_ATTACHMENT0);
        gl.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, readback);
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, oldAlignment);

        int[] argb = ((DataBufferInt) out.getRaster().getDataBuffer()).getData();
        for (int y = 0; y < height; y++) {
            int src = (height - 1 - y) * width * 4;
            int dst = y * width;
            for (int x = 0; x < width; x++, src += 4) {
                int a = readback.get(src + 3) & 0xFF;
                if (a == 0) {
                    argb[dst + x] = 0;
                    continue;
                }
                int r = unpremultiply(readback.get(src) & 0xFF, a);
                int g = unpremultiply(readback.get(src + 1) & 0xFF, a);
                int b = unpremultiply(readback.get(src + 2) & 0xFF, a);
                argb[dst + x] = a << 24 | r << 16 | g << 8 | b;
            }
        }
    }

    static int unpremultiply(int channel, int alpha) {
        return Math.min(255, (channel * 255 + alpha / 2) / alpha);
    }

    /** Deletes the GL objects and destroys the context. Safe to call twice. */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        try {
            GLContext previous = makeCurrent();
            try {
                GL3 gl = context.getGL().getGL3();
                scene.dispose(gl);
                scratch[0] = framebuffer;
                gl.glDeleteFramebuffers(1, scratch, 0);
                scratch[0] = colorRenderbuffer;
                gl.glDeleteRenderbuffers(1, scratch, 0);
            } finally {
                release(previous);
            }
        } finally {
            currentMesh = null;
            currentPicture = null;
            readback = null;
            drawable.destroy();
        }
    }

    private void requireOpen() {
        if (closed) {
            throw new IllegalStateException("OffscreenRenderer is closed");
        }
    }

    /** Makes our context current on this thread; returns the context that was current before, if another. */
    private GLContext makeCurrent() {
        GLContext previous = GLContext.getCurrent();
        if (previous == context) {
            previous = null;
        }
        if (context.makeCurrent() == GLContext.CONTEXT_NOT_CURRENT) {
            throw new GLException("could not make the offscreen OpenGL context current on thread "
                    + Thread.currentThread().getName());
        }
        return previous;
    }

    private void release(GLContext previous) {
        context.release();
        if (previous != null) {
            previous.makeCurrent();
        }
    }
}
