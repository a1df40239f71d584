package org.posegen.editor.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.io.Home;
import org.posegen.io.PoseIO;
import org.posegen.parts.PartedCharacter;
import org.posegen.render.GlSupport;
import org.posegen.render.RenderStyle;
import org.posegen.render.SceneRenderer;
import org.posegen.testutil.GlTestSupport;

/**
 * The body parts as the editor's view draws them (offscreen, the view's own {@link PartLayerView}
 * on a {@link SceneRenderer}), on the default character: with the parts shown, the wireframe is
 * each part's own mesh and the weight heat map each part's own weights.
 */
class PartLayerViewTest {
    private static final int WIRE = 0xFF00FF00;
    private GLOffscreenAutoDrawable drawable;
    private GL3 gl;
    private final LinkedBlockingQueue<Runnable> queue = new LinkedBlockingQueue<>();
    private EditorSession model;
    private final SceneRenderer renderer = new SceneRenderer();
    private final PartLayerView view = new PartLayerView();
    private int w;
    private int h;

    @BeforeEach
    void open() throws InterruptedException {
        GlTestSupport.assumeGl();
        model = new EditorSession(queue::add, EditorApp.defaultDocument(), Mode.POSE);
        model.bindNow();
        model.parts().setOn(true);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (model.parts().shown() == null) {
            assertTrue(System.nanoTime() < end, "the parts were not cut within 30 s");
            Runnable r = queue.poll(50, TimeUnit.MILLISECONDS);
            if (r != null) {
                r.run();
            }
        }
        w = model.picture().getWidth();
        h = model.picture().getHeight();
        drawable = GLDrawableFactory.getFactory(GlSupport.profile())
                .createOffscreenAutoDrawable(null, GlSupport.offscreenCapabilities(), null, w, h);
        drawable.display();
        assertTrue(drawable.getContext().makeCurrent() != GLContext.CONTEXT_NOT_CURRENT, "context current");
        gl = drawable.getGL().getGL3();
        gl.glViewport(0, 0, w, h);
        renderer.init(gl);
        renderer.setMesh(gl, model.mesh());
        renderer.setPicture(gl, model.picture());
    }

    @AfterEach
    void close() {
        if (drawable != null) {
            renderer.dispose(gl);
            drawable.getContext().release();
            drawable.destroy();
        }
        if (model != null) {
            model.close();
        }
    }

    /** The view at scale 1, straight ARGB row by row from the top. */
    private int[] draw(boolean wireframe, boolean weights, int bone) {
        renderer.updatePositions(gl, model.positions());
        boolean parts = view.update(gl, renderer, model.parts(), model.picture(), wireframe, weights, bone);
        for (int frames = 1; view.uploading(); frames++) { // new parts come a few a frame
            assertTrue(frames <= model.parts().shown().partCount() / PartLayerView.PARTS_PER_FRAME + 1, "uploaded in " + frames + " frames");
            parts = view.update(gl, renderer, model.parts(), model.picture(), wireframe, weights, bone);
        }
        assertTrue(parts, "the parts are drawn");
        renderer.draw(gl, 0, 0, w, h, new RenderStyle().wireframeColor(WIRE));
        return GlTestSupport.readStraightArgb(gl, w, h);
    }

    /** Regression: parts cut while fit mode showed the rest picture were not drawn back in pose mode (an empty view). */
    @Test
    void partsCutInFitModeAreDrawnInPoseMode() throws InterruptedException {
        int opaqueBefore = opaque(draw(false, false, -1));
        model.setMode(Mode.FIT);
        int head = model.parts().map().groups().partOf(model.rig().indexOf("head"));
        double[] neck = model.parts().map().groups().joint(head);
        assertTrue(model.parts().cut(new float[]{(float) neck[0] - 20, (float) neck[1] + 8, (float) neck[0] + 20, (float) neck[1] + 8}, 12));
        fitFrame();
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (model.parts().cutting()) { // the parts are cut again while fit mode shows the picture whole
            assertTrue(System.nanoTime() < end, "the parts were not cut within 30 s");
            Runnable r = queue.poll(50, TimeUnit.MILLISECONDS);
            if (r != null) {
                r.run();
            }
        }
        fitFrame();
        model.setMode(Mode.POSE);
        renderer.updatePositions(gl, model.positions());
        assertTrue(view.update(gl, renderer, model.parts(), model.picture(), false, false, -1) && view.uploading(),
                "while the new parts upload, the parts drawn before (same rig) stay on screen");
        int opaqueAfter = opaque(draw(false, false, -1));
        assertEquals(opaqueBefore, opaqueAfter, opaqueBefore / 100.0, "the character is drawn as before the cut");
    }

    private void fitFrame() {
        renderer.updatePositions(gl, model.positions());
        assertFalse(view.update(gl, renderer, model.parts(), model.picture(), false, false, -1), "fit mode: the picture whole");
        renderer.draw(gl, 0, 0, w, h, new RenderStyle());
    }

    private static int opaque(int[] px) {
        int n = 0;
        for (int c : px) {
            n += (c >>> 24) > 0 ? 1 : 0;
        }
        return n;
    }

    @Test
    void theHeatMapOfAnArmBoneIsZeroOnTheTorsoPart() {
        int arm = model.rig().indexOf("upper_arm_l");
        PartedCharacter pc = model.parts().shown();
        int torso = pc.map().groups().partOf(model.rig().indexOf("spine"));
        // the torso's own pixel where the whole canvas gives the arm most weight, while the torso part gives it none
        float[] rest = pc.mesh(torso).restPositions();
        int bestX = -1, bestY = -1;
        double best = 0;
        for (int v = 0; v < pc.mesh(torso).vertexCount(); v++) {
            int x = Math.round(rest[2 * v]), y = Math.round(rest[2 * v + 1]);
            if (pc.map().partAt(Math.min(w - 1, x), Math.min(h - 1, y)) != torso || !zeroAround(pc, torso, arm, x, y)) {
                continue;
            }
            double whole = model.binding().weightAt(x + 0.5, y + 0.5, arm);
            if (whole > best) {
                best = whole;
                bestX = x;
                bestY = y;
            }
        }
        assertTrue(best > 0.05, "the whole canvas gives the arm weight on the torso (" + best + ")");
        int plain = draw(false, false, -1)[bestY * w + bestX];
        int heat = draw(false, true, arm)[bestY * w + bestX];
        // a weight of 0 is the ramp's blue at a quarter opacity over the picture
        float[] blue = {0.23f, 0.30f, 0.75f};
        for (int k = 0; k < 3; k++) {
            int shift = 16 - 8 * k;
            double expected = ((plain >> shift) & 0xFF) * 0.75 + 255 * blue[k] * 0.25;
            assertEquals(expected, (heat >> shift) & 0xFF, 2, "channel " + k + " at " + bestX + "," + bestY
                    + ": the torso part's weight of the arm (the whole canvas gives it " + best + ")");
        }
    }

    /** Whether every vertex of the part within two cells of (x, y) has no weight of the bone. */
    private boolean zeroAround(PartedCharacter pc, int part, int bone, int x, int y) {
        float[] rest = pc.mesh(part).restPositions();
        double r = 2.0 * model.settings().cell();
        for (int v = 0; v < pc.mesh(part).vertexCount(); v++) {
            if (Math.abs(rest[2 * v] - x) <= r && Math.abs(rest[2 * v + 1] - y) <= r && pc.weights(part).get(v, bone) > 0) {
                return false;
            }
        }
        return true;
    }

    @Test
    void theWireframeShowsBothCopiesOfACutEdgeApartInAPose() {
        model.posing().loadPose(PoseIO.read(Home.storedPoses().resolve("cheer.json")));
        PartedCharacter pc = model.parts().shown();
        model.parts().deformShown();
        // a picture point that is a vertex of two parts' meshes whose copies the pose took furthest apart
        Map<Long, int[]> first = new HashMap<>();
        double apart = 0;
        float[] a = null, b = null;
        for (int p = 0; p < pc.partCount(); p++) {
            float[] rest = pc.mesh(p).restPositions(), posed = pc.positions(p);
            for (int v = 0; v < pc.mesh(p).vertexCount(); v++) {
                long key = (long) Math.round(rest[2 * v] * 4) << 32 | Math.round(rest[2 * v + 1] * 4) & 0xFFFFFFFFL;
                int[] other = first.putIfAbsent(key, new int[]{p, v});
                if (other == null) {
                    continue;
                }
                float[] op = pc.positions(other[0]);
                float[] ca = {op[2 * other[1]], op[2 * other[1] + 1]}, cb = {posed[2 * v], posed[2 * v + 1]};
                double d = Math.hypot(ca[0] - cb[0], ca[1] - cb[1]);
                if (d > apart && inside(ca) && inside(cb)) {
                    apart = d;
                    a = ca;
                    b = cb;
                }
            }
        }
        assertTrue(apart > 6, "the parts' copies of a cut vertex move apart (" + apart + " px)");
        int[] wired = draw(true, false, -1), bare = draw(false, false, -1);
        assertTrue(wireNear(wired, a), "the wireframe at one copy " + a[0] + "," + a[1]);
        assertTrue(wireNear(wired, b), "and at the other " + b[0] + "," + b[1]);
        assertFalse(wireNear(bare, a) || wireNear(bare, b), "no wire colour there without the wireframe");
    }

    private boolean inside(float[] p) {
        return p[0] >= 2 && p[1] >= 2 && p[0] < w - 2 && p[1] < h - 2;
    }

    /** Whether a pixel in the wireframe's colour lies within a pixel of picture point p. */
    private boolean wireNear(int[] px, float[] p) {
        int cx = (int) Math.floor(p[0]), cy = (int) Math.floor(p[1]);
        for (int y = cy - 1; y <= cy + 1; y++) {
            for (int x = cx - 1; x <= cx + 1; x++) {
                int c = px[y * w + x];
                if (((c >> 8) & 0xFF) > 200 && ((c >> 16) & 0xFF) < 90 && (c & 0xFF) < 90) {
                    return true;
                }
            }
        }
        return false;
    }
}
