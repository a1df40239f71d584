package org.posegen.render;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLException;
import org.posegen.math.Matrix4;
import org.posegen.mesh.CanvasMesh;

import java.awt.image.BufferedImage;
import java.util.Arrays;

/**
 * The draw shared by offscreen export ({@link OffscreenRenderer}) and the editor's
 * {@code GLJPanel}: a scene of textured {@link MeshLayer}s (the {@link #mainLayer() main layer} is
 * the character; {@link #addLayer more} for body parts or onion skins) with, over them, a
 * per-vertex colour overlay and the wireframe of the main layer, then the bones, control points and
 * brush circle ({@link OverlayGeometry}). The parts: {@link ShaderProgram} builds the programs,
 * {@link PictureTexture} uploads pictures, {@link MeshBuffers} holds a mesh's buffers,
 * {@link OverlayGeometry} tessellates the overlays on the CPU and {@link OverlayBuffer} streams them.
 *
 * <p>Life cycle, as in a {@code GLEventListener}: {@link #init} once per context (compiles the
 * shaders, creates the main layer's buffers and texture and the overlay buffer), then
 * {@link #setMesh}, {@link #setPicture}, {@link #updatePositions} and {@link #draw} as often as
 * needed, then {@link #dispose}, which deletes every GL name, those of added layers included. After
 * a new {@code init} (a new context) the mesh and picture must be set again.
 *
 * <p>Not thread-safe: call every method with the same context current on the calling thread
 * (inside a {@code GLEventListener}, or via {@code GLAutoDrawable.invoke}). Frames do not
 * allocate: {@link #updatePositions} and {@link #draw} reuse direct buffers that grow only when
 * the mesh, the bone count or the control point count grows.
 *
 * <p>Units: positions, views and the brush circle in picture pixels (origin top-left, y down);
 * sizes the style gives in "px" in output pixels of the current viewport.
 *
 * <p>Colours are premultiplied everywhere on the GL side: textures hold premultiplied RGBA, the
 * shaders premultiply vertex colours, blending is {@code glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)},
 * and the target is cleared to {@link RenderStyle#background()} (transparent by default). The target
 * therefore ends up holding premultiplied colour.
 *
 * <p>GL state: {@link #draw} sets blending as above and disables depth test and face culling,
 * and leaves them so; it leaves program 0 and no texture bound, and restores the vertex array
 * that was bound before (JOGL binds a default one in core profile contexts). It draws into the
 * current framebuffer and viewport and sets neither.
 */
public final class SceneRenderer {
    private boolean initialized;
    private ShaderProgram pictureProgram;
    private ShaderProgram colorProgram;
    private int pictureProjectionLocation;
    private int pictureOpacityLocation;
    private int pictureTintLocation;
    private int pictureBoxLocation;
    private int pictureSizeLocation;
    private int colorProjectionLocation;
    private MeshLayer main;
    private MeshLayer[] layers = new MeshLayer[4];
    private MeshLayer[] drawOrder = new MeshLayer[4];
    private int layerCount;
    private OverlayBuffer overlayBuffer;
    private final OverlayGeometry overlay = new OverlayGeometry();

    private final double[] projectionD = new double[16];
    private final float[] projection = new float[16];
    private final int[] viewport = new int[4];
    private final int[] scratch = new int[1];

    /** Creates an uninitialised renderer; no GL is touched until {@link #init}. */
    public SceneRenderer() {
    }

    /** True between {@link #init} and {@link #dispose}. */
    public boolean isInitialized() {
        return initialized;
    }

    /**
     * Compiles the shaders from {@code shaders/*.vert|frag} and creates the main layer and the
     * overlay buffer in the current context. On failure deletes what it created.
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
        try {
            pictureProgram = ShaderProgram.build(gl3, "picture");
            colorProgram = ShaderProgram.build(gl3, "color");
            pictureProjectionLocation = pictureProgram.uniform(gl3, "uProjection");
            pictureOpacityLocation = pictureProgram.uniform(gl3, "uOpacity");
            pictureTintLocation = pictureProgram.uniform(gl3, "uTint");
            pictureBoxLocation = pictureProgram.uniform(gl3, "uTexBox");
            pictureSizeLocation = pictureProgram.uniform(gl3, "uPictureSize");
            colorProjectionLocation = colorProgram.uniform(gl3, "uProjection");
            pictureProgram.use(gl3);
            gl3.glUniform1i(pictureProgram.uniform(gl3, "uPicture"), 0); // texture unit 0
            gl3.glUseProgram(0);
            GlSupport.checkError(gl3, "SceneRenderer.init: shaders");
            initialized = true; // addLayer and dispose below need it
            main = addLayer(gl);
            overlayBuffer = new OverlayBuffer(gl3);
        } catch (RuntimeException | Error e) {
            initialized = true;
            try {
                dispose(gl);
            } catch (RuntimeException cleanup) {
                e.addSuppressed(cleanup);
            }
            throw e;
        }
    }

    /** Largest picture side {@link #setPicture} accepts in this context ({@code GL_MAX_TEXTURE_SIZE}). */
    public int maxTextureSize() {
        requireInitialized();
        return main.ownTexture().maxSize();
    }

    /**
     * The character's layer, draw order 0: {@link #setMesh}, {@link #setPicture},
     * {@link #updatePositions} and {@link #setTriangleOrder} act on it, and the vertex colour
     * overlay and the wireframe are drawn from its mesh.
     */
    public MeshLayer mainLayer() {
        requireInitialized();
        return main;
    }

    /**
     * Adds a layer with its own mesh buffers and texture (both empty), drawn at draw order 0 until
     * set otherwise. Allocates; add layers when the scene changes, not per frame.
     */
    public MeshLayer addLayer(GL gl) {
        requireInitialized();
        MeshLayer layer = new MeshLayer(gl, 0);
        if (layerCount == layers.length) {
            layers = Arrays.copyOf(layers, 2 * layerCount);
            drawOrder = new MeshLayer[layers.length];
        }
        layers[layerCount++] = layer;
        return layer;
    }

    /**
     * Removes a layer added by {@link #addLayer} and deletes its GL names.
     *
     * @throws IllegalArgumentException for the main layer or a layer not in this scene
     * @throws IllegalStateException if another layer still {@linkplain MeshLayer#shareTextureOf shares} its texture
     */
    public void removeLayer(GL gl, MeshLayer layer) {
        requireInitialized();
        int index = -1;
        for (int i = 0; i < layerCount; i++) {
            if (layers[i] == layer) {
                index = i;
            }
        }
        if (layer == main || index < 0) {
            throw new IllegalArgumentException(layer == main ? "the main layer cannot be removed"
                    : "that layer is not in this scene");
        }
        for (int i = 0; i < layerCount; i++) {
            if (layers[i].sharesTextureOf(layer)) {
                throw new IllegalStateException("another layer still draws with this layer's texture; remove it first");
            }
        }
        System.arraycopy(layers, index + 1, layers, index, layerCount - index - 1);
        layers[--layerCount] = null;
        layer.dispose(gl);
    }

    /** Number of layers, the main one included (1 after {@link #init}). */
    public int layerCount() {
        return layerCount;
    }

    /**
     * Uploads the picture as the main layer's texture (see {@link MeshLayer#setPicture}).
     *
     * @param picture any {@link BufferedImage} type, or null to draw no picture
     * @throws IllegalArgumentException if a side exceeds {@link #maxTextureSize()}
     */
    public void setPicture(GL gl, BufferedImage picture) {
        requireInitialized();
        main.setPicture(gl, picture);
    }

    /** How many pictures {@link #setPicture} has uploaded since {@link #init} (for tests). */
    int pictureUploadCount() {
        return main == null ? 0 : main.ownTexture().uploadCount();
    }

    /**
     * Uploads the main layer's mesh (see {@link MeshLayer#setMesh}): positions, uvs, triangles in
     * mesh order, wireframe edges; resets any triangle order.
     *
     * @param mesh the canvas, or null to draw no mesh
     */
    public void setMesh(GL gl, CanvasMesh mesh) {
        requireInitialized();
        main.setMesh(gl, mesh);
    }

    /** Vertex count of the mesh last given to {@link #setMesh} (0 if none). */
    public int vertexCount() {
        return main == null ? 0 : main.vertexCount();
    }

    /**
     * Replaces the main layer's deformed vertex positions; no allocation.
     *
     * @param positions x y per vertex in picture pixels, exactly {@code 2 * vertexCount()} floats
     */
    public void updatePositions(GL gl, float[] positions) {
        requireInitialized();
        main.updatePositions(gl, positions);
    }

    /**
     * Sets the order the main layer's triangles are drawn in; later triangles cover earlier ones.
     * Triangles not listed are not drawn; a triangle listed twice is drawn twice. Allocates only if
     * the list is longer than any before it.
     *
     * @param order triangle numbers (0 .. triangleCount - 1, the i-th triple of
     *              {@link CanvasMesh#triangles()}), or null for mesh order
     */
    public void setTriangleOrder(GL gl, int[] order) {
        requireInitialized();
        main.setTriangleOrder(gl, order);
    }

    /**
     * Clears the current viewport's framebuffer to the style's background and draws, in this
     * order: the layers' pictures (lowest draw order first), each followed by its own vertex colours,
     * the style's vertex colour overlay and wireframe of the main layer, the other layers' own
     * wireframes, the bones (the selected one last), the control points, the brush circle. The
     * rectangle {@code view} of the picture (in picture pixels) fills the current viewport, its
     * top-left corner at the viewport's top-left; sizes in output pixels (bone minimum width,
     * control point squares) are measured against the viewport.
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
        MeshBuffers mainMesh = main.buffers();
        int vertexCount = mainMesh.vertexCount();
        float[] vertexColors = style.vertexColors();
        checkColors(vertexColors, vertexCount, "vertex colours");
        for (int i = 0; i < layerCount; i++) {
            if (layers[i] != main) {
                checkColors(layers[i].vertexColors(), layers[i].vertexCount(), "a layer's vertex colours");
            }
        }
        GL3 gl3 = gl.getGL3();
        int previousVao = GlBuffers.boundVertexArray(gl3, scratch);
        gl3.glGetIntegerv(GL.GL_VIEWPORT, viewport, 0);
        float pixelsPerUnit = viewport[2] / viewWidth;
        float unitsPerPixel = pixelsPerUnit > 0f ? 1f / pixelsPerUnit : 1f;
        overlay.build(style, unitsPerPixel); // before any GL call: a bad style throws with GL state untouched
        Matrix4.toFloats(Matrix4.ortho(viewX, viewY, viewWidth, viewHeight, projectionD), projection);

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

        colorProgram.use(gl3);
        gl3.glUniformMatrix4fv(colorProjectionLocation, 1, false, projection, 0);
        drawLayers(gl3, style.showPicture(), style.pictureOpacity());

        colorProgram.use(gl3);
        if (vertexColors != null && mainMesh.hasTriangles()) {
            mainMesh.drawColored(gl3, vertexColors);
        }
        if (style.showWireframe() && mainMesh.hasEdges()) {
            mainMesh.drawEdges(gl3, style.wireframeColor());
        }
        for (int i = 0; i < layerCount; i++) {
            MeshLayer layer = drawOrder[i];
            if (layer != main && layer.wireframe() && layer.visible() && layer.buffers().hasEdges()) {
                layer.buffers().drawEdges(gl3, style.wireframeColor());
            }
        }
        overlayBuffer.draw(gl3, overlay);
        gl3.glBindVertexArray(previousVao);
        gl3.glUseProgram(0);
    }

    /**
     * Every visible layer with triangles, lowest draw order first: its picture at its opacity (when
     * {@code pictures} and it has one), then its own vertex colours (not the main layer's). Leaves
     * either program in use.
     */
    private void drawLayers(GL3 gl3, boolean pictures, float styleOpacity) {
        sortLayers();
        boolean pictureInUse = false;
        boolean projectionSet = false;
        for (int i = 0; i < layerCount; i++) {
            MeshLayer layer = drawOrder[i];
            float opacity = styleOpacity * layer.opacity();
            if (!layer.visible() || !layer.buffers().hasTriangles()) {
                continue;
            }
            if (pictures && layer.texture().hasPicture() && opacity > 0f) {
                if (!pictureInUse) {
                    pictureProgram.use(gl3);
                    pictureInUse = true;
                    if (!projectionSet) {
                        gl3.glUniformMatrix4fv(pictureProjectionLocation, 1, false, projection, 0);
                        projectionSet = true;
                    }
                }
                gl3.glUniform1f(pictureOpacityLocation, opacity);
                float[] t = layer.tintRgba();
                gl3.glUniform4f(pictureTintLocation, t[0], t[1], t[2], t[3]);
                float[] place = layer.texture().place();
                gl3.glUniform4f(pictureBoxLocation, place[0], place[1], place[2], place[3]);
                gl3.glUniform2f(pictureSizeLocation, place[4], place[5]);
                layer.texture().bind(gl3);
                layer.buffers().drawTriangles(gl3);
            }
            float[] colors = layer.vertexColors();
            if (layer != main && colors != null) {
                if (pictureInUse) {
                    gl3.glBindTexture(GL.GL_TEXTURE_2D, 0);
                    colorProgram.use(gl3);
                    pictureInUse = false;
                }
                layer.buffers().drawColored(gl3, colors);
            }
        }
        if (pictureInUse) {
            gl3.glBindTexture(GL.GL_TEXTURE_2D, 0);
        }
    }

    private static void checkColors(float[] rgba, int vertexCount, String what) {
        if (rgba != null && vertexCount > 0 && rgba.length != 4 * vertexCount) {
            throw new IllegalArgumentException(what + " have " + rgba.length + " floats, needs "
                    + 4 * vertexCount + " (r g b a for each of " + vertexCount + " vertices)");
        }
    }

    /** Fills {@link #drawOrder} with the layers by draw order, stable (insertion sort; no allocation). */
    private void sortLayers() {
        for (int i = 0; i < layerCount; i++) {
            MeshLayer layer = layers[i];
            int j = i;
            while (j > 0 && drawOrder[j - 1].drawOrder() > layer.drawOrder()) {
                drawOrder[j] = drawOrder[j - 1];
                j--;
            }
            drawOrder[j] = layer;
        }
    }

    /**
     * Deletes every GL name this renderer created (programs, every layer's vertex arrays, buffers
     * and texture, the overlay buffer). Safe to call twice; the renderer can be
     * {@link #init initialised} again afterwards.
     */
    public void dispose(GL gl) {
        if (!initialized) {
            return;
        }
        GL3 gl3 = gl.getGL3();
        if (pictureProgram != null) {
            pictureProgram.dispose(gl3);
        }
        if (colorProgram != null) {
            colorProgram.dispose(gl3);
        }
        for (int i = 0; i < layerCount; i++) {
            layers[i].dispose(gl);
            layers[i] = null;
            drawOrder[i] = null;
        }
        if (overlayBuffer != null) {
            overlayBuffer.dispose(gl3);
        }
        pictureProgram = colorProgram = null;
        overlayBuffer = null;
        main = null;
        layerCount = 0;
        initialized = false;
        GlSupport.checkError(gl3, "SceneRenderer.dispose");
    }

    private void requireInitialized() {
        if (!initialized) {
            throw new IllegalStateException("SceneRenderer is not initialised; call init(gl) with a current context");
        }
    }
}
