package org.posegen.render;

import org.posegen.skeleton.BoneKite;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLException;
import org.posegen.mesh.CanvasMesh;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * The GL code shared by offscreen export ({@link OffscreenRenderer}) and the editor's
 * {@code GLJPanel}: draws the textured canvas mesh, a per-vertex colour overlay, the wireframe,
 * the bones, the control points and a brush circle.
 *
 * <p>Life cycle, as in a {@code GLEventListener}: {@link #init} once per context (compiles the
 * shaders, creates the vertex arrays, buffers and texture), then {@link #setMesh},
 * {@link #setPicture}, {@link #updatePositions} and {@link #draw} as often as needed, then
 * {@link #dispose}, which deletes every GL name. After a new {@code init} (a new context) the mesh
 * and picture must be set again.
 *
 * <p>Not thread-safe: call every method with the same context current on the calling thread
 * (inside a {@code GLEventListener}, or via {@code GLAutoDrawable.invoke}). Frames do not
 * allocate: {@link #updatePositions} and {@link #draw} reuse direct buffers that grow only when
 * the mesh, the bone count or the control point count grows.
 *
 * <p>Colours are premultiplied everywhere on the GL side: the picture texture holds premultiplied
 * RGBA, the shaders premultiply vertex colours, blending is
 * {@code glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)}, and the target is cleared to
 * {@link RenderStyle#background()} (transparent by default). The target therefore ends up holding
 * premultiplied colour.
 *
 * <p>GL state: {@link #draw} sets blending as above and disables depth test and face culling,
 * and leaves them so; it leaves program 0 and no texture bound, and restores the vertex array
 * that was bound before (JOGL binds a default one in core profile contexts). It draws into the
 * current framebuffer and viewport and sets neither.
 */
public final class SceneRenderer {
    /** Floats per overlay vertex: x y r g b a. */
    private static final int OVERLAY_STRIDE_FLOATS = 6;
    /** A bone's fill is at least this many output pixels wide on each side of its axis. */
    private static final float MIN_BONE_HALF_WIDTH_PX = 2.5f;
    /** Outline colour of control point squares. */
    private static final int CONTROL_POINT_OUTLINE = 0xE0101010;
    /** Line segments of a brush circle's outline. */
    private static final int CIRCLE_SEGMENTS = 64;

    private boolean initialized;
    private int pictureProgram;
    private int colorProgram;
    private int pictureProjectionLocation;
    private int pictureSamplerLocation;
    private int pictureOpacityLocation;
    private int colorProjectionLocation;

    private int meshVao;
    private int wireVao;
    private int overlayVao;
    private int positionVbo;
    private int uvVbo;
    private int colorVbo;
    private int triangleEbo;
    private int edgeEbo;
    private int overlayVbo;
    private int texture;
    private int maxTextureSize;

    private int vertexCount;
    private int[] meshTriangles;
    private int drawIndexCount;
    private int triangleEboCapacity;
    private int edgeIndexCount;
    private int overlayVboCapacity;
    private boolean hasPicture;
    private int pictureUploads;

    private FloatBuffer positionBuffer;
    private FloatBuffer colorBuffer;
    private IntBuffer indexBuffer;
    private FloatBuffer overlayBuffer;
    private final float[] projection = new float[16];
    private final int[] viewport = new int[4];
    private final float[] kite = new float[8];
    private final int[] scratch = new int[8];

    /** Creates an uninitialised renderer; no GL is touched until {@link #init}. */
    public SceneRenderer() {
    }

    /** True between {@link #init} and {@link #dispose}. */
    public boolean isInitialized() {
        return initialized;
    }

    /**
     * Compiles the shaders from {@code shaders/*.vert|frag} and creates the vertex arrays, buffers
     * and texture in the current context.
     *
     * @throws IllegalStateException if already initialised and not disposed
     * @throws GLException if a shader does not compile or link, or GL reports an error
     */
    public void init(GL gl) {
        if (initialized) {
            throw new IllegalStateException("SceneRenderer is already initialised; dispose it first");
        }
        GL3 gl3 = gl.getGL3();
        GlSupport.checkError(gl3, "SceneRenderer.init: errors pending before init");
        int previousVao = boundVertexArray(gl3);
        pictureProgram = buildProgram(gl3, "picture");
        colorProgram = buildProgram(gl3, "color");
        pictureProjectionLocation = uniform(gl3, pictureProgram, "uProjection");
        pictureSamplerLocation = uniform(gl3, pictureProgram, "uPicture");
        pictureOpacityLocation = uniform(gl3, pictureProgram, "uOpacity");
        colorProjectionLocation = uniform(gl3, colorProgram, "uProjection");
        gl3.glUseProgram(pictureProgram);
        gl3.glUniform1i(pictureSamplerLocation, 0);
        gl3.glUseProgram(0);
        GlSupport.checkError(gl3, "SceneRenderer.init: shaders");

        gl3.glGenVertexArrays(3, scratch, 0);
        meshVao = scratch[0];
        wireVao = scratch[1];
        overlayVao = scratch[2];
        gl3.glGenBuffers(6, scratch, 0);
        positionVbo = scratch[0];
        uvVbo = scratch[1];
        colorVbo = scratch[2];
        triangleEbo = scratch[3];
        edgeEbo = scratch[4];
        overlayVbo = scratch[5];
        gl3.glGenTextures(1, scratch, 0);
        texture = scratch[0];

        gl3.glBindVertexArray(meshVao);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, positionVbo);
        gl3.glVertexAttribPointer(ShaderAttributes.POSITION, 2, GL.GL_FLOAT, false, 0, 0L);
        gl3.glEnableVertexAttribArray(ShaderAttributes.POSITION);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, uvVbo);
        gl3.glVertexAttribPointer(ShaderAttributes.UV, 2, GL.GL_FLOAT, false, 0, 0L);
        gl3.glEnableVertexAttribArray(ShaderAttributes.UV);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, colorVbo);
        gl3.glVertexAttribPointer(ShaderAttributes.COLOR, 4, GL.GL_FLOAT, false, 0, 0L);
        // COLOR stays disabled here; draw() enables it only for the vertex colour overlay.
        gl3.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, triangleEbo);

        gl3.glBindVertexArray(wireVao);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, positionVbo);
        gl3.glVertexAttribPointer(ShaderAttributes.POSITION, 2, GL.GL_FLOAT, false, 0, 0L);
        gl3.glEnableVertexAttribArray(ShaderAttributes.POSITION);
        gl3.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, edgeEbo);

        gl3.glBindVertexArray(overlayVao);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, overlayVbo);
        int stride = OVERLAY_STRIDE_FLOATS * Float.BYTES;
        gl3.glVertexAttribPointer(ShaderAttributes.POSITION, 2, GL.GL_FLOAT, false, stride, 0L);
        gl3.glEnableVertexAttribArray(ShaderAttributes.POSITION);
        gl3.glVertexAttribPointer(ShaderAttributes.COLOR, 4, GL.GL_FLOAT, false, stride, 2L * Float.BYTES);
        gl3.glEnableVertexAttribArray(ShaderAttributes.COLOR);

        gl3.glBindVertexArray(previousVao);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
        gl3.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE, scratch, 0);
        maxTextureSize = scratch[0];
        GlSupport.checkError(gl3, "SceneRenderer.init: vertex arrays and buffers");

        vertexCount = 0;
        meshTriangles = null;
        drawIndexCount = 0;
        triangleEboCapacity = 0;
        edgeIndexCount = 0;
        overlayVboCapacity = 0;
        hasPicture = false;
        initialized = true;
    }

    /** Largest picture side {@link #setPicture} accepts in this context ({@code GL_MAX_TEXTURE_SIZE}). */
    public int maxTextureSize() {
        requireInitialized();
        return maxTextureSize;
    }

    /**
     * Uploads the picture as the mesh texture: premultiplied RGBA8 with trilinear filtering
     * (linear within and between mipmap levels) and clamped edges. Premultiplying before upload
     * means filtering never blends in the colour of transparent pixels, so anti-aliased edges show
     * no dark fringe. Allocates a buffer of the picture's size; call it when the picture changes,
     * not per frame.
     *
     * @param picture any {@link BufferedImage} type, or null to draw no picture
     * @throws IllegalArgumentException if a side exceeds {@link #maxTextureSize()}
     */
    public void setPicture(GL gl, BufferedImage picture) {
        requireInitialized();
        if (picture == null) {
            hasPicture = false;
            return;
        }
        int w = picture.getWidth();
        int h = picture.getHeight();
        if (w > maxTextureSize || h > maxTextureSize) {
            throw new IllegalArgumentException("picture is " + w + "x" + h
                    + " pixels, larger than this OpenGL's maximum texture size " + maxTextureSize);
        }
        ByteBuffer pixels = Buffers.newDirectByteBuffer(w * h * 4);
        int[] row = new int[w];
        for (int y = 0; y < h; y++) { // top row first: texture row 0 is v = 0, the picture's top
            picture.getRGB(0, y, w, 1, row, 0, w);
            for (int x = 0; x < w; x++) {
                int argb = row[x];
                int a = argb >>> 24;
                pixels.put((byte) premultiply((argb >> 16) & 0xFF, a));
                pixels.put((byte) premultiply((argb >> 8) & 0xFF, a));
                pixels.put((byte) premultiply(argb & 0xFF, a));
                pixels.put((byte) a);
            }
        }
        pixels.flip();

        GL3 gl3 = gl.getGL3();
        gl3.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT, scratch, 0);
        int oldAlignment = scratch[0];
        gl3.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        gl3.glActiveTexture(GL.GL_TEXTURE0);
        gl3.glBindTexture(GL.GL_TEXTURE_2D, texture);
        gl3.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, pixels);
        gl3.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, oldAlignment);
        gl3.glGenerateMipmap(GL.GL_TEXTURE_2D);
        gl3.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR);
        gl3.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
        gl3.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
        gl3.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
        gl3.glBindTexture(GL.GL_TEXTURE_2D, 0);
        GlSupport.checkError(gl3, "SceneRenderer.setPicture " + w + "x" + h);
        hasPicture = true;
        pictureUploads++;
    }

    /** How many pictures {@link #setPicture} has uploaded since construction (for tests). */
    int pictureUploadCount() {
        return pictureUploads;
    }

    /**
     * Uploads a mesh: its current {@link CanvasMesh#positions()} (dynamic buffer), its uvs (static
     * buffer), its triangles in mesh order, and its distinct edges for the wireframe. Resets any
     * {@link #setTriangleOrder triangle order}. Call it when the mesh is replaced or re-triangulated;
     * per frame use {@link #updatePositions}.
     *
     * @param mesh the canvas, or null to draw no mesh
     */
    public void setMesh(GL gl, CanvasMesh mesh) {
        requireInitialized();
        if (mesh == null) {
            vertexCount = 0;
            meshTriangles = null;
            drawIndexCount = 0;
            edgeIndexCount = 0;
            return;
        }
        int n = mesh.vertexCount();
        float[] positions = mesh.positions();
        float[] uvs = mesh.uvs();
        int[] triangles = mesh.triangles();
        if (positions.length != 2 * n || uvs.length != 2 * n || triangles.length % 3 != 0) {
            throw new IllegalArgumentException("inconsistent mesh: " + positions.length + " position floats, "
                    + uvs.length + " uv floats, " + triangles.length + " indices for " + n + " vertices");
        }
        GL3 gl3 = gl.getGL3();
        positionBuffer = ensureCapacity(positionBuffer, 2 * n);
        colorBuffer = ensureCapacity(colorBuffer, 4 * n);
        positionBuffer.clear();
        positionBuffer.put(positions).flip();
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, positionVbo);
        gl3.glBufferData(GL.GL_ARRAY_BUFFER, (long) positions.length * Float.BYTES, positionBuffer, GL.GL_DYNAMIC_DRAW);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, uvVbo);
        gl3.glBufferData(GL.GL_ARRAY_BUFFER, (long) uvs.length * Float.BYTES, Buffers.newDirectFloatBuffer(uvs),
                GL.GL_STATIC_DRAW);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, colorVbo);
        gl3.glBufferData(GL.GL_ARRAY_BUFFER, (long) n * 4 * Float.BYTES, null, GL.GL_DYNAMIC_DRAW);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);

        indexBuffer = ensureCapacity(indexBuffer, triangles.length);
        indexBuffer.clear();
        indexBuffer.put(triangles).flip();
        int previousVao = boundVertexArray(gl3);
        gl3.glBindVertexArray(meshVao); // the element buffer binding is vertex array state
        gl3.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, triangleEbo);
        gl3.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, (long) triangles.length * Integer.BYTES, indexBuffer,
                GL.GL_DYNAMIC_DRAW);
        int[] edges = OverlayGeometry.uniqueEdges(triangles);
        gl3.glBindVertexArray(wireVao);
        gl3.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, edgeEbo);
        gl3.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, (long) edges.length * Integer.BYTES,
                Buffers.newDirectIntBuffer(edges), GL.GL_STATIC_DRAW);
        gl3.glBindVertexArray(previousVao);
        GlSupport.checkError(gl3, "SceneRenderer.setMesh (" + n + " vertices, " + triangles.length / 3 + " triangles)");

        vertexCount = n;
        meshTriangles = triangles;
        drawIndexCount = triangles.length;
        triangleEboCapacity = triangles.length;
        edgeIndexCount = edges.length;
    }

    /** Vertex count of the mesh last given to {@link #setMesh} (0 if none). */
    public int vertexCount() {
        return vertexCount;
    }

    /**
     * Replaces the deformed vertex positions with {@code glBufferSubData}; no allocation.
     *
     * @param positions x y per vertex in picture pixels, exactly {@code 2 * vertexCount()} floats
     */
    public void updatePositions(GL gl, float[] positions) {
        requireInitialized();
        if (positions.length != 2 * vertexCount) {
            throw new IllegalArgumentException("positions have " + positions.length + " floats, needs "
                    + 2 * vertexCount + " (x y for each of " + vertexCount + " vertices)");
        }
        if (vertexCount == 0) {
            return;
        }
        positionBuffer.clear();
        positionBuffer.put(positions, 0, positions.length).flip();
        GL3 gl3 = gl.getGL3();
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, positionVbo);
        gl3.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, (long) positions.length * Float.BYTES, positionBuffer);
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
    }

    /**
     * Sets the order the mesh's triangles are drawn in; later triangles cover earlier ones.
     * Triangles not listed are not drawn; a triangle listed twice is drawn twice. Allocates only if
     * the list is longer than any before it.
     *
     * @param order triangle numbers (0 .. triangleCount - 1, the i-th triple of
     *              {@link CanvasMesh#triangles()}), or null for mesh order
     */
    public void setTriangleOrder(GL gl, int[] order) {
        requireInitialized();
        if (meshTriangles == null) {
            if (order == null || order.length == 0) {
                return;
            }
            throw new IllegalStateException("no mesh set; call setMesh before setTriangleOrder");
        }
        int triangleCount = meshTriangles.length / 3;
        int count;
        if (order == null) {
            count = meshTriangles.length;
            indexBuffer = ensureCapacity(indexBuffer, count);
            indexBuffer.clear();
            indexBuffer.put(meshTriangles);
        } else {
            count = order.length * 3;
            indexBuffer = ensureCapacity(indexBuffer, count);
            indexBuffer.clear();
            for (int i = 0; i < order.length; i++) {
                int t = order[i];
                if (t < 0 || t >= triangleCount) {
                    throw new IllegalArgumentException("triangle order[" + i + "] = " + t
                            + " is not a triangle of the mesh (0.." + (triangleCount - 1) + ")");
                }
                indexBuffer.put(meshTriangles, 3 * t, 3);
            }
        }
        indexBuffer.flip();
        GL3 gl3 = gl.getGL3();
        int previousVao = boundVertexArray(gl3);
        gl3.glBindVertexArray(meshVao);
        gl3.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, triangleEbo);
        if (count <= triangleEboCapacity) {
            gl3.glBufferSubData(GL.GL_ELEMENT_ARRAY_BUFFER, 0, (long) count * Integer.BYTES, indexBuffer);
        } else {
            gl3.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, (long) count * Integer.BYTES, indexBuffer, GL.GL_DYNAMIC_DRAW);
            triangleEboCapacity = count;
        }
        gl3.glBindVertexArray(previousVao);
        drawIndexCount = count;
    }

    /**
     * Clears the current viewport's framebuffer to the style's background and draws, in this
     * order: the picture, the vertex colour overlay, the wireframe, the bones (the selected one
     * last), the control points, the brush circle. The rectangle {@code view} of the picture (in picture pixels)
     * fills the current viewport, its top-left corner at the viewport's top-left; sizes in output
     * pixels (bone minimum width, control point squares) are measured against the viewport.
     *
     * @param viewX      picture x shown at the viewport's left edge
     * @param viewY      picture y shown at the viewport's top edge
     * @param viewWidth  picture pixels across the viewport, positive
     * @param viewHeight picture pixels down the viewport, positive
     */
    public void draw(GL gl, float viewX, float viewY, float viewWidth, float viewHeight, RenderStyle style) {
        requireInitialized();
        if (!(viewWidth > 0f) || !(viewHeight > 0f)) {
            throw new IllegalArgumentException("view must have a positive size, got " + viewWidth + "x" + viewHeight);
        }
        float[] vertexColors = style.vertexColors();
        if (vertexColors != null && vertexCount > 0 && vertexColors.length != 4 * vertexCount) {
            throw new IllegalArgumentException("vertex colours have " + vertexColors.length + " floats, needs "
                    + 4 * vertexCount + " (r g b a for each of " + vertexCount + " vertices)");
        }
        GL3 gl3 = gl.getGL3();
        int previousVao = boundVertexArray(gl3);
        gl3.glGetIntegerv(GL.GL_VIEWPORT, viewport, 0);
        float pixelsPerUnit = viewport[2] / viewWidth;
        float unitsPerPixel = pixelsPerUnit > 0f ? 1f / pixelsPerUnit : 1f;
        ortho(viewX, viewY, viewWidth, viewHeight);

        int bg = style.background();
        float bgA = (bg >>> 24) / 255f;
        gl3.glClearColor(((bg >> 16) & 0xFF) / 255f * bgA, ((bg >> 8) & 0xFF) / 255f * bgA,
                (bg & 0xFF) / 255f * bgA, bgA);
        gl3.glClear(GL.GL_COLOR_BUFFER_BIT);
        gl3.glDisable(GL.GL_DEPTH_TEST);
        gl3.glDisable(GL.GL_CULL_FACE);
        gl3.glEnable(GL.GL_BLEND);
        gl3.glBlendEquation(GL.GL_FUNC_ADD);
        gl3.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA);

        if (style.showPicture() && hasPicture && drawIndexCount > 0 && style.pictureOpacity() > 0f) {
            gl3.glUseProgram(pictureProgram);
            gl3.glUniformMatrix4fv(pictureProjectionLocation, 1, false, projection, 0);
            gl3.glUniform1f(pictureOpacityLocation, style.pictureOpacity());
            gl3.glActiveTexture(GL.GL_TEXTURE0);
            gl3.glBindTexture(GL.GL_TEXTURE_2D, texture);
            gl3.glBindVertexArray(meshVao);
            gl3.glDrawElements(GL.GL_TRIANGLES, drawIndexCount, GL.GL_UNSIGNED_INT, 0L);
            gl3.glBindTexture(GL.GL_TEXTURE_2D, 0);
        }

        gl3.glUseProgram(colorProgram);
        gl3.glUniformMatrix4fv(colorProjectionLocation, 1, false, projection, 0);
        if (vertexColors != null && drawIndexCount > 0) {
            colorBuffer.clear();
            colorBuffer.put(vertexColors, 0, vertexColors.length).flip();
            gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, colorVbo);
            gl3.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, (long) vertexColors.length * Float.BYTES, colorBuffer);
            gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
            gl3.glBindVertexArray(meshVao);
            gl3.glEnableVertexAttribArray(ShaderAttributes.COLOR);
            gl3.glDrawElements(GL.GL_TRIANGLES, drawIndexCount, GL.GL_UNSIGNED_INT, 0L);
            gl3.glDisableVertexAttribArray(ShaderAttributes.COLOR);
        }

        if (style.showWireframe() && edgeIndexCount > 0) {
            int c = style.wireframeColor();
            // COLOR is not an enabled array in wireVao, so every vertex takes this constant value.
            gl3.glVertexAttrib4f(ShaderAttributes.COLOR, ((c >> 16) & 0xFF) / 255f, ((c >> 8) & 0xFF) / 255f,
                    (c & 0xFF) / 255f, (c >>> 24) / 255f);
            gl3.glBindVertexArray(wireVao);
            gl3.glDrawElements(GL.GL_LINES, edgeIndexCount, GL.GL_UNSIGNED_INT, 0L);
        }

        drawOverlays(gl3, style, unitsPerPixel);
        gl3.glBindVertexArray(previousVao);
        gl3.glUseProgram(0);
    }

    /** Bones (fill, then outline), control points (fill, then outline) and the brush circle from one vertex buffer. */
    private void drawOverlays(GL3 gl3, RenderStyle style, float unitsPerPixel) {
        float[] segments = style.boneSegments();
        int bones = style.showBones() && segments != null ? segments.length / 4 : 0;
        float[] points = style.controlPoints();
        int pointCount = points != null ? points.length / 2 : 0;
        int circles = style.hasBrushCircle() ? 2 : 0; // a dark loop just outside, then the coloured one
        if (bones == 0 && pointCount == 0 && circles == 0) {
            return;
        }
        int boneFillStart = 0;
        int boneLineStart = boneFillStart + 6 * bones;
        int pointFillStart = boneLineStart + 8 * bones;
        int pointLineStart = pointFillStart + 6 * pointCount;
        int circleStart = pointLineStart + 8 * pointCount;
        int total = circleStart + circles * CIRCLE_SEGMENTS;
        overlayBuffer = ensureCapacity(overlayBuffer, total * OVERLAY_STRIDE_FLOATS);
        FloatBuffer b = overlayBuffer;
        b.clear(); // the previous frame left its limit; absolute puts below must reach the whole capacity

        int selected = style.selectedBone() < bones ? style.selectedBone() : -1;
        float minHalf = MIN_BONE_HALF_WIDTH_PX * unitsPerPixel;
        float fillAlpha = style.boneFillAlpha();
        int slot = 0;
        for (int i = 0; i <= bones; i++) {
            // Every bone but the selected one in order, then the selected one on top.
            int bone = i < bones ? i : selected;
            if (bone < 0 || (i < bones && bone == selected)) {
                continue;
            }
            int color = bone == selected ? style.selectedBoneColor() : style.boneColor();
            int s = 4 * bone;
            if (!BoneKite.kite(segments[s], segments[s + 1], segments[s + 2], segments[s + 3], minHalf, kite)) {
                for (int k = 0; k < 8; k += 2) { // no length: degenerate, draws nothing
                    kite[k] = segments[s];
                    kite[k + 1] = segments[s + 1];
                }
            }
            int f = boneFillStart + 6 * slot;
            putCorner(b, f, 0, color, fillAlpha);
            putCorner(b, f + 1, 1, color, fillAlpha);
            putCorner(b, f + 2, 2, color, fillAlpha);
            putCorner(b, f + 3, 0, color, fillAlpha);
            putCorner(b, f + 4, 2, color, fillAlpha);
            putCorner(b, f + 5, 3, color, fillAlpha);
            int l = boneLineStart + 8 * slot;
            for (int k = 0; k < 4; k++) {
                putCorner(b, l + 2 * k, k, color, 1f);
                putCorner(b, l + 2 * k + 1, (k + 1) % 4, color, 1f);
            }
            slot++;
        }
        int drawnBones = slot;

        float half = style.controlPointSizePx() * 0.5f * unitsPerPixel;
        for (int p = 0; p < pointCount; p++) {
            float x = points[2 * p];
            float y = points[2 * p + 1];
            kite[0] = x - half; kite[1] = y - half; // reuse the corner scratch: a square, clockwise
            kite[2] = x + half; kite[3] = y - half;
            kite[4] = x + half; kite[5] = y + half;
            kite[6] = x - half; kite[7] = y + half;
            int f = pointFillStart + 6 * p;
            int color = style.controlPointColor();
            putCorner(b, f, 0, color, 1f);
            putCorner(b, f + 1, 1, color, 1f);
            putCorner(b, f + 2, 2, color, 1f);
            putCorner(b, f + 3, 0, color, 1f);
            putCorner(b, f + 4, 2, color, 1f);
            putCorner(b, f + 5, 3, color, 1f);
            int l = pointLineStart + 8 * p;
            for (int k = 0; k < 4; k++) {
                putCorner(b, l + 2 * k, k, CONTROL_POINT_OUTLINE, 1f);
                putCorner(b, l + 2 * k + 1, (k + 1) % 4, CONTROL_POINT_OUTLINE, 1f);
            }
        }

        for (int k = 0; k < circles; k++) {
            float r = style.brushCircleRadius() + (k == 0 ? unitsPerPixel : 0f);
            int color = k == 0 ? CONTROL_POINT_OUTLINE : style.brushCircleColor();
            for (int i = 0; i < CIRCLE_SEGMENTS; i++) {
                double a = 2 * Math.PI * i / CIRCLE_SEGMENTS;
                kite[0] = style.brushCircleX() + (float) (r * Math.cos(a));
                kite[1] = style.brushCircleY() + (float) (r * Math.sin(a));
                putCorner(b, circleStart + k * CIRCLE_SEGMENTS + i, 0, color, 1f);
            }
        }

        b.position(0).limit(total * OVERLAY_STRIDE_FLOATS);
        long bytes = (long) total * OVERLAY_STRIDE_FLOATS * Float.BYTES;
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, overlayVbo);
        if (bytes <= overlayVboCapacity) {
            gl3.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, bytes, b);
        } else {
            gl3.glBufferData(GL.GL_ARRAY_BUFFER, bytes, b, GL.GL_DYNAMIC_DRAW);
            overlayVboCapacity = (int) bytes;
        }
        gl3.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
        gl3.glBindVertexArray(overlayVao);
        if (drawnBones > 0) {
            gl3.glDrawArrays(GL.GL_TRIANGLES, boneFillStart, 6 * drawnBones);
            gl3.glDrawArrays(GL.GL_LINES, boneLineStart, 8 * drawnBones);
        }
        if (pointCount > 0) {
            gl3.glDrawArrays(GL.GL_TRIANGLES, pointFillStart, 6 * pointCount);
            gl3.glDrawArrays(GL.GL_LINES, pointLineStart, 8 * pointCount);
        }
        for (int k = 0; k < circles; k++) {
            gl3.glDrawArrays(GL.GL_LINE_LOOP, circleStart + k * CIRCLE_SEGMENTS, CIRCLE_SEGMENTS);
        }
    }

    /** Writes overlay vertex {@code vertex}: corner {@code corner} of the scratch quad, in a colour. */
    private void putCorner(FloatBuffer b, int vertex, int corner, int argb, float alphaFactor) {
        int i = vertex * OVERLAY_STRIDE_FLOATS;
        b.put(i, kite[2 * corner]);
        b.put(i + 1, kite[2 * corner + 1]);
        b.put(i + 2, ((argb >> 16) & 0xFF) / 255f);
        b.put(i + 3, ((argb >> 8) & 0xFF) / 255f);
        b.put(i + 4, (argb & 0xFF) / 255f);
        b.put(i + 5, (argb >>> 24) / 255f * alphaFactor);
    }

    /**
     * Deletes every GL name this renderer created (programs, vertex arrays, buffers, texture).
     * Safe to call twice; the renderer can be {@link #init initialised} again afterwards.
     */
    public void dispose(GL gl) {
        if (!initialized) {
            return;
        }
        GL3 gl3 = gl.getGL3();
        gl3.glDeleteProgram(pictureProgram);
        gl3.glDeleteProgram(colorProgram);
        scratch[0] = meshVao;
        scratch[1] = wireVao;
        scratch[2] = overlayVao;
        gl3.glDeleteVertexArrays(3, scratch, 0);
        scratch[0] = positionVbo;
        scratch[1] = uvVbo;
        scratch[2] = colorVbo;
        scratch[3] = triangleEbo;
        scratch[4] = edgeEbo;
        scratch[5] = overlayVbo;
        gl3.glDeleteBuffers(6, scratch, 0);
        scratch[0] = texture;
        gl3.glDeleteTextures(1, scratch, 0);
        pictureProgram = colorProgram = 0;
        meshVao = wireVao = overlayVao = 0;
        positionVbo = uvVbo = colorVbo = triangleEbo = edgeEbo = overlayVbo = 0;
        texture = 0;
        vertexCount = 0;
        meshTriangles = null;
        drawIndexCount = edgeIndexCount = 0;
        hasPicture = false;
        initialized = false;
        GlSupport.checkError(gl3, "SceneRenderer.dispose");
    }

    /** Column-major orthographic projection: the view rectangle to clip space, y down. */
    private void ortho(float x, float y, float w, float h) {
        Arrays.fill(projection, 0f);
        projection[0] = 2f / w;
        projection[5] = -2f / h;
        projection[10] = -1f;
        projection[12] = -1f - 2f * x / w;
        projection[13] = 1f + 2f * y / h;
        projection[15] = 1f;
    }

    /**
     * The vertex array bound now, restored after our draws: JOGL binds a default one in core
     * profile contexts and its own code (e.g. GLJPanel's blit) may rely on it.
     */
    private int boundVertexArray(GL3 gl3) {
        gl3.glGetIntegerv(GL3.GL_VERTEX_ARRAY_BINDING, scratch, 0);
        return scratch[0];
    }

    private void requireInitialized() {
        if (!initialized) {
            throw new IllegalStateException("SceneRenderer is not initialised; call init(gl) with a current context");
        }
    }

    static int premultiply(int channel, int alpha) {
        return (channel * alpha + 127) / 255;
    }

    private static FloatBuffer ensureCapacity(FloatBuffer buffer, int floats) {
        if (buffer == null || buffer.capacity() < floats) {
            return Buffers.newDirectFloatBuffer(Math.max(floats, 16));
        }
        return buffer;
    }

    private static IntBuffer ensureCapacity(IntBuffer buffer, int ints) {
        if (buffer == null || buffer.capacity() < ints) {
            return Buffers.newDirectIntBuffer(Math.max(ints, 16));
        }
        return buffer;
    }

    private static int uniform(GL3 gl, int program, String name) {
        int location = gl.glGetUniformLocation(program, name);
        if (location < 0) {
            throw new GLException("shader uniform " + name + " not found");
        }
        return location;
    }

    private static int buildProgram(GL3 gl, String name) {
        int vertex = compile(gl, GL3.GL_VERTEX_SHADER, "shaders/" + name + ".vert");
        int fragment = compile(gl, GL3.GL_FRAGMENT_SHADER, "shaders/" + name + ".frag");
        int program = gl.glCreateProgram();
        gl.glAttachShader(program, vertex);
        gl.glAttachShader(program, fragment);
        gl.glBindAttribLocation(program, ShaderAttributes.POSITION, ShaderAttributes.POSITION_NAME);
        gl.glBindAttribLocation(program, ShaderAttributes.UV, ShaderAttributes.UV_NAME);
        gl.glBindAttribLocation(program, ShaderAttributes.COLOR, ShaderAttributes.COLOR_NAME);
        gl.glBindFragDataLocation(program, 0, ShaderAttributes.FRAG_COLOR_NAME);
        gl.glLinkProgram(program);
        int[] status = new int[1];
        gl.glGetProgramiv(program, GL3.GL_LINK_STATUS, status, 0);
        String log = programLog(gl, program);
        gl.glDetachShader(program, vertex);
        gl.glDetachShader(program, fragment);
        gl.glDeleteShader(vertex);
        gl.glDeleteShader(fragment);
        if (status[0] == GL.GL_FALSE) {
            gl.glDeleteProgram(program);
            throw new GLException("Error linking shader program " + name + ": " + log);
        }
        GlSupport.checkError(gl, "SceneRenderer: link " + name);
        return program;
    }

    private static int compile(GL3 gl, int type, String resource) {
        String source = readResource(resource);
        int shader = gl.glCreateShader(type);
        gl.glShaderSource(shader, 1, new String[] {source}, (IntBuffer) null);
        gl.glCompileShader(shader);
        int[] status = new int[1];
        gl.glGetShaderiv(shader, GL3.GL_COMPILE_STATUS, status, 0);
        if (status[0] == GL.GL_FALSE) {
            int[] length = new int[1];
            gl.glGetShaderiv(shader, GL3.GL_INFO_LOG_LENGTH, length, 0);
            byte[] log = new byte[Math.max(1, length[0])];
            gl.glGetShaderInfoLog(shader, log.length, length, 0, log, 0);
            gl.glDeleteShader(shader);
            throw new GLException("Error compiling shader " + resource + ": "
                    + new String(log, 0, length[0], StandardCharsets.UTF_8).trim());
        }
        return shader;
    }

    private static String programLog(GL3 gl, int program) {
        int[] length = new int[1];
        gl.glGetProgramiv(program, GL3.GL_INFO_LOG_LENGTH, length, 0);
        if (length[0] <= 1) {
            return "";
        }
        byte[] log = new byte[length[0]];
        gl.glGetProgramInfoLog(program, log.length, length, 0, log, 0);
        return new String(log, 0, length[0], StandardCharsets.UTF_8).trim();
    }

    private static String readResource(String resource) {
        try (InputStream in = SceneRenderer.class.getClassLoader().getResourceAsStream(resource)) {
            if (in == null) {
                throw new GLException("Shader resource not found on the class path: " + resource);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new GLException("Error reading shader resource " + resource + ": " + e.getMessage(), e);
        }
    }
}
