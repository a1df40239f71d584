package org.posegen.render;

import com.jogamp.opengl.GL;
import org.posegen.mesh.CanvasMesh;

import java.awt.image.BufferedImage;

/**
 * One textured mesh of a {@link SceneRenderer} scene: its own GL buffers ({@link MeshBuffers}), a
 * picture texture (its own, or {@linkplain #shareTextureOf shared} with another layer), a draw
 * order and an opacity. The scene draws its layers' pictures lowest {@link #drawOrder()} first
 * (behind), layers of equal order in the order they were added; the {@link SceneRenderer#mainLayer()
 * main layer} (order 0) is the character, and also carries the style's vertex colour overlay and
 * wireframe; another layer can carry its own ({@link #vertexColors}, {@link #wireframe}), e.g. each
 * body part its weights and its mesh.
 *
 * <p>Uses: one layer per body part, each with its own picture; "onion skin" copies of the
 * character at other frames, which share the main layer's texture, have their own positions, an
 * opacity below 1 and a negative draw order. See {@code notes/render-api.md}.
 *
 * <p>Created by {@link SceneRenderer#addLayer} (or the main layer by {@link SceneRenderer#init});
 * valid until {@link SceneRenderer#removeLayer} or {@link SceneRenderer#dispose}, after which every
 * method throws {@link IllegalStateException}. Threads and allocation: as {@link SceneRenderer}:
 * the same context current on the calling thread; {@link #updatePositions} and drawing do not allocate.
 */
public final class MeshLayer {
    private final MeshBuffers mesh;
    private final PictureTexture ownTexture;
    private PictureTexture texture;
    private int drawOrder;
    private float opacity = 1f;
    private final float[] tint = new float[4]; // r g b amount, 0..1
    private boolean visible = true;
    private float[] vertexColors;
    private boolean wireframe;
    private boolean disposed;

    MeshLayer(GL gl, int drawOrder) {
        this.mesh = new MeshBuffers(gl.getGL3());
        this.ownTexture = new PictureTexture(gl.getGL3());
        this.texture = ownTexture;
        this.drawOrder = drawOrder;
    }

    /**
     * Uploads the mesh (positions, uvs, triangles in mesh order, wireframe edges); resets any
     * triangle order. Call it when the mesh is replaced or re-triangulated; per frame use
     * {@link #updatePositions}.
     *
     * @param mesh the canvas, or null to draw nothing in this layer
     */
    public void setMesh(GL gl, CanvasMesh mesh) {
        requireLive();
        this.mesh.setMesh(gl.getGL3(), mesh);
    }

    /**
     * Replaces the deformed vertex positions; no allocation.
     *
     * @param positions x y per vertex in picture pixels, exactly {@code 2 * vertexCount()} floats
     */
    public void updatePositions(GL gl, float[] positions) {
        requireLive();
        mesh.updatePositions(gl.getGL3(), positions);
    }

    /**
     * The order this layer's triangles are drawn in; later ones cover earlier ones; triangles not
     * listed are not drawn. Allocates only if the list is longer than any before it.
     *
     * @param order triangle numbers (the i-th triple of {@link CanvasMesh#triangles()}), or null for mesh order
     */
    public void setTriangleOrder(GL gl, int[] order) {
        requireLive();
        mesh.setTriangleOrder(gl.getGL3(), order);
    }

    /**
     * Uploads a picture into this layer's own texture (premultiplied, trilinear) and draws with
     * it from now on, ending any {@link #shareTextureOf sharing}. Allocates; not per frame.
     *
     * @param picture the texture, or null to draw no picture in this layer
     * @throws IllegalArgumentException if a side exceeds {@link SceneRenderer#maxTextureSize()}
     */
    public void setPicture(GL gl, BufferedImage picture) {
        requireLive();
        ownTexture.upload(gl.getGL3(), picture);
        texture = ownTexture;
    }

    /**
     * Like {@link #setPicture(GL, BufferedImage)} for a picture of part of the one the mesh's uvs
     * cover (a body part's texture cropped to its box): its pixel (0, 0) is picture pixel ({@code x},
     * {@code y}) of a {@code pictureWidth x pictureHeight} picture. Drawn, it shows the same pixels
     * as the whole picture with transparent pixels around the crop would.
     */
    public void setPicture(GL gl, BufferedImage picture, int x, int y, int pictureWidth, int pictureHeight) {
        requireLive();
        ownTexture.upload(gl.getGL3(), picture, x, y, pictureWidth, pictureHeight);
        texture = ownTexture;
    }

    /**
     * Draws with {@code other}'s texture (as it is now and after later uploads to it) instead of
     * uploading the same picture again, e.g. for onion skins of the main layer. No GL call.
     */
    public void shareTextureOf(MeshLayer other) {
        requireLive();
        other.requireLive();
        texture = other.texture;
    }

    /** True if this layer draws with the texture {@code other} owns. */
    boolean sharesTextureOf(MeshLayer other) {
        return other != this && texture == other.ownTexture;
    }

    /** Vertex count of the mesh last set (0 if none). */
    public int vertexCount() {
        return mesh.vertexCount();
    }

    /** Lower orders are drawn first, behind; the main layer has 0. */
    public int drawOrder() {
        return drawOrder;
    }

    /** Sets the {@link #drawOrder()}; takes effect at the next draw. */
    public MeshLayer drawOrder(int order) {
        requireLive();
        this.drawOrder = order;
        return this;
    }

    /** Multiplies the style's picture opacity for this layer, 0..1 (default 1). */
    public float opacity() {
        return opacity;
    }

    /** Sets the {@link #opacity()}, e.g. 0.25 for an onion skin. */
    public MeshLayer opacity(float alpha) {
        requireLive();
        if (!(alpha >= 0f && alpha <= 1f)) {
            throw new IllegalArgumentException("layer opacity must be in 0..1, got " + alpha);
        }
        this.opacity = alpha;
        return this;
    }

    /**
     * Tints the layer's picture: {@code amount} (0..1) of each pixel's colour replaced by {@code rgb}
     * (0xRRGGBB), its alpha kept; 0 (the default) draws the picture as it is. E.g. onion skins of
     * earlier and later frames in two colours.
     */
    public MeshLayer tint(int rgb, float amount) {
        requireLive();
        if (!(amount >= 0f && amount <= 1f)) {
            throw new IllegalArgumentException("tint amount must be in 0..1, got " + amount);
        }
        tint[0] = ((rgb >> 16) & 0xFF) / 255f;
        tint[1] = ((rgb >> 8) & 0xFF) / 255f;
        tint[2] = (rgb & 0xFF) / 255f;
        tint[3] = amount;
        return this;
    }

    /** The tint as r g b amount (0..1), for the scene's draw; the live array. */
    float[] tintRgba() {
        return tint;
    }

    /** Whether the layer's picture is drawn at all (default true). */
    public boolean visible() {
        return visible;
    }

    /** Shows or hides the layer without deleting its GL objects. */
    public MeshLayer visible(boolean show) {
        requireLive();
        this.visible = show;
        return this;
    }

    /**
     * Colours drawn over this layer's own picture, before the layers in front of it cover it (a
     * heat map of the layer's weights): r g b a per vertex, 0..1, straight alpha, exactly {@code 4 *
     * vertexCount()} floats when drawn; read at every draw (the live array); null (the default)
     * for none. Drawn while the layer is {@link #visible}. The main layer's overlay comes from the
     * style ({@link RenderStyle#vertexColors}) instead and this is ignored for it.
     */
    public MeshLayer vertexColors(float[] rgba) {
        requireLive();
        this.vertexColors = rgba;
        return this;
    }

    /** The layer's own vertex colours, or null. */
    public float[] vertexColors() {
        return vertexColors;
    }

    /**
     * Whether this layer's mesh edges are drawn, in the style's {@link RenderStyle#wireframeColor()},
     * over every layer's picture (with the main layer's wireframe); default false. Drawn while the
     * layer is {@link #visible}. The main layer's follows the style's {@link RenderStyle#showWireframe()}.
     */
    public MeshLayer wireframe(boolean show) {
        requireLive();
        this.wireframe = show;
        return this;
    }

    /** Whether the layer's own wireframe is drawn. */
    public boolean wireframe() {
        return wireframe;
    }

    /** The GL buffers of this layer's mesh, for the scene's draw. */
    MeshBuffers buffers() {
        return mesh;
    }

    /** The texture to draw with, for the scene's draw. */
    PictureTexture texture() {
        return texture;
    }

    /** The texture this layer uploads into. */
    PictureTexture ownTexture() {
        return ownTexture;
    }

    /** Deletes this layer's buffers and own texture; later calls throw. */
    void dispose(GL gl) {
        if (disposed) {
            return;
        }
        mesh.dispose(gl.getGL3());
        ownTexture.dispose(gl.getGL3());
        disposed = true;
    }

    private void requireLive() {
        if (disposed) {
            throw new IllegalStateException("this mesh layer was removed or its SceneRenderer disposed");
        }
    }
}
