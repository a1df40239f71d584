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
 * texture (tinted in its part's colour when the tint is on), triangle order and its part's draw rank; otherwise the main
 * layer with the picture, or the picture tinted by part. With the parts shown the wireframe and the
 * weight heat map are each part's own: its mesh, and its weights (the character's restricted to the
 * part's bones and its joints' bands), so the user sees how each part is skinned. Uploads only when
 * {@link BodyParts#revision()} moved; per frame it deforms the parts and updates their positions
 * (the heat maps are made again only for new parts or another bone). Also paints the cut tool's stroke. GL methods on the GL thread with the context current.
 */
final class PartLayerView {
    /** The cut stroke: white over a dark edge, legible on any part's tint (a red line vanished on the red torso). */
    private static final Color STROKE = Color.WHITE;
    private static final Color STROKE_EDGE = new Color(0, 0, 0, 170);
    private MeshLayer[] layers = new MeshLayer[0];
    private int uploaded = -1;
    private PartedCharacter uploadedParts;
    private BufferedImage mainPicture;
    private float[][] heat;
    private PartedCharacter heatOf;
    private int heatBone;

    /** The GL objects are gone (a new context) or the picture was uploaded elsewhere: upload everything again. */
    void forget(boolean contextLost) {
        if (contextLost) {
            layers = new MeshLayer[0];
        }
        uploaded = -1;
        uploadedParts = null;
        mainPicture = null;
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
        if (parts.revision() != uploaded || pc != uploadedParts) { // also the same parts again after fit mode showed none
            int n = pc == null ? 0 : pc.partCount();
            while (layers.length > n) {
                r.removeLayer(gl, layers[layers.length - 1]);
                layers = java.util.Arrays.copyOf(layers, layers.length - 1);
            }
            while (layers.length < n) {
                layers = java.util.Arrays.copyOf(layers, layers.length + 1);
                layers[layers.length - 1] = r.addLayer(gl);
            }
            for (int p = 0; p < n; p++) {
                layers[p].setMesh(gl, pc.mesh(p));
                layers[p].setTriangleOrder(gl, pc.triangleOrder(p));
                layers[p].setPicture(gl, pc.texture(p));
                layers[p].drawOrder(1 + pc.map().groups().drawRank(p));
            }
            BufferedImage want = main != null ? main : picture;
            if (want != mainPicture) {
                r.setPicture(gl, want);
                mainPicture = want;
            }
            uploaded = parts.revision();
            uploadedParts = pc;
        }
        if (pc != null) {
            parts.deformShown();
            float[][] heat = weights ? heat(pc, selectedBone) : null;
            for (int p = 0; p < layers.length; p++) {
                layers[p].updatePositions(gl, pc.positions(p));
                layers[p].tint(PartMapImage.colour(p), parts.tinted() ? (float) PartMapImage.TINT : 0f);
                layers[p].vertexColors(heat == null ? null : heat[p]).wireframe(wireframe);
            }
        }
        r.mainLayer().visible(pc == null);
        return pc != null;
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
