package org.posegen.editor.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;

import com.jogamp.opengl.GL;
import org.posegen.editor.BodyParts;
import org.posegen.editor.tools.PartCutTool;
import org.posegen.editor.tools.Tool;
import org.posegen.parts.PartMapImage;
import org.posegen.parts.PartedCharacter;
import org.posegen.picking.Camera;
import org.posegen.render.MeshLayer;
import org.posegen.render.SceneRenderer;

/**
 * What the view draws of the body parts: with parts shown (pose mode, parts on, bound) one
 * {@link MeshLayer} per part over the scene's main layer, which is hidden, each with its own mesh,
 * texture (tinted in its part's colour when the tint is on), triangle order and its part's draw rank;
 * otherwise the main layer with the picture, or the picture tinted by part. With the parts shown the
 * wireframe and the weight heat map are each part's own: its mesh, and its weights (the character's
 * restricted to the part's bones and its joints' bands), so the user sees how each part is skinned.
 *
 * <p>New parts are uploaded {@link #PARTS_PER_FRAME} parts a frame into layers of their own (when
 * a part's texture was the whole picture's size, uploading all of them at once held the editor's
 * thread for over a second; now each is cropped to its part's box), while the parts drawn before stay on screen if they are of the same
 * rig, else the main layer; {@link #uploading()} asks for the next frame. Fit mode hides the part
 * layers and keeps them, so going back to pose mode uploads nothing. Per frame it deforms the parts
 * and updates their positions (the heat maps are made again only for new parts or another bone).
 * Also paints the cut tool's stroke. GL methods on the GL thread with the context current.
 */
final class PartLayerView {
    /** How many parts' meshes and textures are uploaded in one frame. */
    static final int PARTS_PER_FRAME = 2;
    /** The cut stroke: white over a dark edge, legible on any part's tint (a red line vanished on the red torso). */
    private static final Color STROKE = Color.WHITE;
    private static final Color STROKE_EDGE = new Color(0, 0, 0, 170);
    private MeshLayer[] layers = new MeshLayer[0];
    private PartedCharacter drawn; // the parts in layers, complete
    private MeshLayer[] next = new MeshLayer[0];
    private PartedCharacter coming; // the parts being uploaded into next
    private int comingDone;
    private BufferedImage mainPicture;
    private int mainVersion;
    private float[][] heat;
    private PartedCharacter heatOf;
    private int heatBone;

    /** The GL objects are gone (a new context) or the picture was uploaded elsewhere: upload everything again. */
    void forget(boolean contextLost) {
        if (contextLost) {
            layers = new MeshLayer[0];
            next = new MeshLayer[0];
        }
        drawn = null;
        coming = null;
        mainPicture = null;
    }

    /** True while new parts are being uploaded: the view should draw another frame soon. */
    boolean uploading() {
        return coming != null;
    }

    /**
     * Before each draw: uploads what changed, moves the parts to the pose, shows either the parts or
     * the main layer. With the parts shown, each part carries its own wireframe and heat map (its
     * own mesh and weights), and the caller draws neither for the main layer.
     *
     * @param wireframe    whether the wireframe is shown
     * @param weights      whether the heat map is shown
     * @param selectedBone the bone whose weights the heat map shows, or -1 (each vertex's dominant bone)
     * @return whether the parts are drawn instead of the main layer
     */
    boolean update(GL gl, SceneRenderer r, BodyParts parts, BufferedImage picture, boolean wireframe, boolean weights,
                   int selectedBone) {
        PartedCharacter pc = parts.shown();
        BufferedImage main = parts.tintedPicture();
        BufferedImage want = main != null ? main : picture;
        if (want != mainPicture || main != null && parts.tintedVersion() != mainVersion) { // the tint changes in place
            r.setPicture(gl, want);
            mainPicture = want;
            mainVersion = parts.tintedVersion();
        }
        if (pc == null || pc == drawn) {
            coming = null; // no parts now, or back to those drawn before the others were done
        } else {
            upload(gl, r, pc);
        }
        boolean old = pc != null && drawn != null && drawn != pc && drawn.character().rig() == pc.character().rig();
        PartedCharacter show = pc == drawn || old ? drawn : null;
        for (MeshLayer l : next) {
            l.visible(false);
        }
        for (MeshLayer l : layers) {
            l.visible(show != null);
        }
        if (show != null) {
            parts.deform(show);
            float[][] h = weights ? heat(show, selectedBone) : null;
            for (int p = 0; p < layers.length; p++) {
                layers[p].updatePositions(gl, show.positions(p));
                layers[p].tint(PartMapImage.colour(p), parts.tinted() ? (float) PartMapImage.TINT : 0f);
                layers[p].vertexColors(h == null ? null : h[p]).wireframe(wireframe);
            }
        }
        r.mainLayer().visible(show == null);
        return show != null;
    }

    /** Uploads the next parts of {@code pc} into layers of its own; when all are there, they replace the layers drawn. */
    private void upload(GL gl, SceneRenderer r, PartedCharacter pc) {
        int n = pc.partCount();
        if (pc != coming) {
            coming = pc;
            comingDone = 0;
            next = resize(gl, r, next, n);
        }
        for (int k = 0; k < PARTS_PER_FRAME && comingDone < n; k++, comingDone++) {
            int p = comingDone;
            next[p].setMesh(gl, pc.mesh(p));
            next[p].setTriangleOrder(gl, pc.triangleOrder(p));
            next[p].setPicture(gl, pc.texture(p), pc.textureX(p), pc.textureY(p), pc.map().width(), pc.map().height());
            next[p].drawOrder(1 + pc.map().groups().drawRank(p));
        }
        if (comingDone == n) {
            MeshLayer[] t = layers;
            layers = next;
            next = t;
            drawn = pc;
            coming = null;
        }
    }

    /** {@code have} with layers added or removed to make {@code n}. */
    private static MeshLayer[] resize(GL gl, SceneRenderer r, MeshLayer[] have, int n) {
        MeshLayer[] out = java.util.Arrays.copyOf(have, n);
        for (int p = n; p < have.length; p++) {
            r.removeLayer(gl, have[p]);
        }
        for (int p = have.length; p < n; p++) {
            out[p] = r.addLayer(gl);
        }
        return out;
    }

    /** Each part's heat map of its own weights, recomputed when the parts or the bone changed. */
    private float[][] heat(PartedCharacter pc, int bone) {
        if (pc != heatOf || bone != heatBone) {
            heat = new float[pc.partCount()][];
            for (int p = 0; p < heat.length; p++) {
                heat[p] = new float[4 * pc.mesh(p).vertexCount()];
                HeatMap.write(pc.weights(p), bone, heat[p]);
            }
            heatOf = pc;
            heatBone = bone;
        }
        return heat;
    }

    /** Paints the cut tool's stroke over the view while it is drawn. */
    static void paintStroke(Graphics2D g, Tool tool, Camera camera) {
        if (!(tool instanceof PartCutTool cut)) {
            return;
        }
        float[] s = cut.stroke();
        if (s.length < 4) {
            return;
        }
        Path2D.Double path = new Path2D.Double();
        path.moveTo(camera.toScreenX(s[0]), camera.toScreenY(s[1]));
        for (int k = 2; k < s.length; k += 2) {
            path.lineTo(camera.toScreenX(s[k]), camera.toScreenY(s[k + 1]));
        }
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(STROKE_EDGE);
        g.setStroke(new BasicStroke(5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path);
        g.setColor(STROKE);
        g.setStroke(new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path);
    }
}
