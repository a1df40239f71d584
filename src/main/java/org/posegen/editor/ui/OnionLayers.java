package org.posegen.editor.ui;

import com.jogamp.opengl.GL;
import org.posegen.editor.EditorSession;
import org.posegen.editor.OnionSkin;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.MeshLayer;
import org.posegen.render.SceneRenderer;

/**
 * The onion skin in the GL view: two {@link MeshLayer}s behind the character, sharing its texture,
 * drawn faint ({@link #OPACITY}) and tinted (the key before red, the key after blue) with the positions of the {@link OnionSkin} (the keys before and
 * after the playhead). Positions are uploaded only when they changed. Called from the view's
 * {@code GLEventListener}, with its context current; does not allocate per frame.
 */
final class OnionLayers {
    /** How strongly a skin is drawn. */
    static final float OPACITY = 0.35f;
    /** The skins' colours, before and after the playhead (red and blue, as animation tools show them), and how much. */
    static final int[] TINTS = {0xFF5A4A, 0x4AA8FF};
    static final float TINT_AMOUNT = 0.55f;

    private OnionSkin skin;
    private boolean shown;
    private final MeshLayer[] layers = new MeshLayer[2];
    private long uploaded = -1;
    private int[] uploadedOrder;

    /** The skin to draw, or null for none. */
    void setSkin(OnionSkin s) {
        skin = s;
        uploaded = -1;
    }

    boolean shown() {
        return shown;
    }

    void setShown(boolean show) {
        shown = show;
        uploaded = -1;
    }

    /** Creates the layers in a new context (after the renderer's init). */
    void init(GL gl, SceneRenderer r) {
        for (int i = 0; i < layers.length; i++) {
            layers[i] = r.addLayer(gl).drawOrder(-1 - i).opacity(OPACITY).tint(TINTS[i], TINT_AMOUNT).visible(false);
            layers[i].shareTextureOf(r.mainLayer());
        }
        uploaded = -1;
        uploadedOrder = null;
    }

    /** The mesh was replaced: upload it to the layers. */
    void setMesh(GL gl, CanvasMesh mesh) {
        for (MeshLayer l : layers) {
            if (l != null) {
                l.setMesh(gl, mesh);
            }
        }
        uploaded = -1;
        uploadedOrder = null;
    }

    /** Before a frame: the skins' positions and visibility, the character's triangle order. */
    void update(GL gl, EditorSession model, int[] triangleOrder) {
        if (layers[0] == null) {
            return;
        }
        if (triangleOrder != uploadedOrder) {
            for (MeshLayer l : layers) {
                l.setTriangleOrder(gl, triangleOrder);
            }
            uploadedOrder = triangleOrder;
        }
        boolean on = shown && skin != null && model.character() != null;
        long version = on ? skin.update(model) : -2;
        if (version == uploaded) {
            return;
        }
        uploaded = version;
        for (int side = 0; side < layers.length; side++) {
            float[] p = on ? skin.positions(side) : null;
            boolean fits = p != null && p.length == 2 * layers[side].vertexCount();
            if (fits) {
                layers[side].updatePositions(gl, p);
            }
            layers[side].visible(fits);
        }
    }

    /** The context is going away; the renderer deletes the layers. */
    void dispose() {
        layers[0] = layers[1] = null;
    }
}
