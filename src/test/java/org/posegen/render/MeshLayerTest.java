package org.posegen.render;

import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.testutil.GlTestSupport;

import java.awt.image.BufferedImage;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.posegen.render.TestPictures.assertColor;

/** Several textured layers in one scene: own textures, draw order, opacity, shared textures, removal, a layer's own colours and wireframe. */
class MeshLayerTest {
    private GLOffscreenAutoDrawable drawable;
    private GL3 gl;

    @BeforeEach
    void createContext() {
        GlTestSupport.assumeGl();
        drawable = GLDrawableFactory.getFactory(GlSupport.profile())
                .createOffscreenAutoDrawable(null, GlSupport.offscreenCapabilities(), null, 40, 20);
        drawable.display();
        assertTrue(drawable.getContext().makeCurrent() != GLContext.CONTEXT_NOT_CURRENT, "context current");
        gl = drawable.getGL().getGL3();
        gl.glViewport(0, 0, 40, 20);
    }

    @AfterEach
    void destroyContext() {
        if (drawable != null) {
            drawable.getContext().release();
            drawable.destroy();
        }
    }

    @Test
    void layersDrawTheirOwnTexturesLowestDrawOrderFirst() {
        CanvasMesh whole = CanvasBuilder.build(40, 20, 10, null);
        SceneRenderer scene = new SceneRenderer();
        scene.init(gl);
        scene.setMesh(gl, whole);
        scene.setPicture(gl, TestPictures.flat(40, 20, 0xFFFF0000));
        MeshLayer part = scene.addLayer(gl);
        part.setMesh(gl, whole);
        float[] left = leftHalf(whole); // covers x 0..20 only
        part.updatePositions(gl, left);
        part.setPicture(gl, TestPictures.flat(40, 20, 0xFF0000FF));
        assertEquals(2, scene.layerCount());

        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        int[] px = read(40, 20);
        assertColor(0xFF0000FF, px[10 * 40 + 5], 0, "the added layer (same order, added later) lies in front");
        assertColor(0xFFFF0000, px[10 * 40 + 35], 0, "the main layer shows where the part is not");

        part.drawOrder(-1);
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        px = read(40, 20);
        assertColor(0xFFFF0000, px[10 * 40 + 5], 0, "a lower draw order goes behind the main layer");

        part.drawOrder(1).visible(false);
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        assertColor(0xFFFF0000, read(40, 20)[10 * 40 + 5], 0, "a hidden layer is not drawn");
        GlSupport.checkError(gl, "after drawing layers");
        scene.dispose(gl);
    }

    @Test
    void anOnionSkinSharesTheMainTextureAtItsOwnOpacityBehindTheCharacter() {
        CanvasMesh whole = CanvasBuilder.build(40, 20, 10, null);
        SceneRenderer scene = new SceneRenderer();
        scene.init(gl);
        scene.setMesh(gl, whole);
        scene.updatePositions(gl, leftHalf(whole)); // the character covers x 0..20
        scene.setPicture(gl, TestPictures.flat(40, 20, 0xFF00FF00));
        MeshLayer onion = scene.addLayer(gl).drawOrder(-1).opacity(0.25f);
        onion.setMesh(gl, whole); // at another frame: covers everything
        onion.shareTextureOf(scene.mainLayer());

        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        int[] px = read(40, 20);
        assertColor(0xFF00FF00, px[10 * 40 + 5], 0, "the character covers its onion skin");
        assertColor(0x4000FF00, px[10 * 40 + 35], 2, "the onion skin alone at a quarter opacity");
        assertEquals(1, scene.pictureUploadCount(), "the shared texture is not uploaded again");
        onion.tint(0xFF0000, 1f);
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        px = read(40, 20);
        assertColor(0x40FF0000, px[10 * 40 + 35], 2, "tinted all red, at a quarter opacity");
        assertColor(0xFF00FF00, px[10 * 40 + 5], 0, "the character is not tinted");
        onion.tint(0xFF0000, 0.5f);
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        assertColor(0x40808000, read(40, 20)[10 * 40 + 35], 3, "half tinted: half red, half green");
        assertThrows(IllegalArgumentException.class, () -> onion.tint(0xFF0000, 2f));

        assertThrows(IllegalArgumentException.class, () -> scene.removeLayer(gl, scene.mainLayer()));
        assertThrows(IllegalArgumentException.class, () -> onion.opacity(1.5f));
        scene.removeLayer(gl, onion);
        assertEquals(1, scene.layerCount());
        assertThrows(IllegalStateException.class, () -> onion.drawOrder(0), "a removed layer refuses use");
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        assertEquals(0, read(40, 20)[10 * 40 + 35], "the removed onion skin is gone");
        scene.dispose(gl);
    }

    @Test
    void aLayerWhoseTextureIsSharedCannotBeRemovedFirst() {
        SceneRenderer scene = new SceneRenderer();
        scene.init(gl);
        MeshLayer owner = scene.addLayer(gl);
        MeshLayer user = scene.addLayer(gl);
        user.shareTextureOf(owner);
        assertThrows(IllegalStateException.class, () -> scene.removeLayer(gl, owner));
        scene.removeLayer(gl, user);
        scene.removeLayer(gl, owner);
        scene.dispose(gl);
    }

    @Test
    void disposeDeletesTheNamesOfAddedLayersToo() {
        boolean[] before = liveNames();
        SceneRenderer scene = new SceneRenderer();
        scene.init(gl);
        for (int i = 0; i < 6; i++) { // past the initial layer array capacity
            MeshLayer layer = scene.addLayer(gl).drawOrder(-i);
            layer.setMesh(gl, CanvasBuilder.build(40, 20, 10, null));
            layer.setPicture(gl, TestPictures.flat(4, 4, 0xFF808080));
        }
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        scene.dispose(gl);
        boolean[] after = liveNames();
        for (int name = 0; name < after.length; name++) {
            assertFalse(after[name] && !before[name], "GL name " + name + " still exists after dispose");
        }
        GlSupport.checkError(gl, "after dispose");
    }

    /** Which names 1..127 are live buffers, vertex arrays, textures or programs, as one flag per name and kind. */
    private boolean[] liveNames() {
        int max = 128;
        boolean[] live = new boolean[4 * max];
        for (int i = 1; i < max; i++) {
            live[i] = gl.glIsBuffer(i);
            live[max + i] = gl.glIsVertexArray(i);
            live[2 * max + i] = gl.glIsTexture(i);
            live[3 * max + i] = gl.glIsProgram(i);
        }
        return live;
    }

    /** The current framebuffer as straight-alpha ARGB, top row first. */
    @Test
    void aLayersColoursLieOverItsPictureAndUnderTheLayersInFront() {
        CanvasMesh whole = CanvasBuilder.build(40, 20, 10, null);
        SceneRenderer scene = new SceneRenderer();
        scene.init(gl);
        scene.mainLayer().visible(false);
        MeshLayer back = scene.addLayer(gl).drawOrder(1);
        back.setMesh(gl, whole);
        back.setPicture(gl, TestPictures.flat(40, 20, 0xFF0000FF));
        float[] red = new float[4 * whole.vertexCount()];
        for (int v = 0; v < whole.vertexCount(); v++) {
            red[4 * v] = 1;
            red[4 * v + 3] = 0.5f;
        }
        back.vertexColors(red);
        MeshLayer front = scene.addLayer(gl).drawOrder(2);
        front.setMesh(gl, whole);
        float[] left = leftHalf(whole); // covers x 0..20 only
        front.updatePositions(gl, left);
        front.setPicture(gl, TestPictures.flat(40, 20, 0xFF00FF00));

        scene.draw(gl, 0, 0, 40, 20, new RenderStyle());
        int[] px = read(40, 20);
        assertColor(0xFF00FF00, px[10 * 40 + 5], 0, "the front layer covers the back layer's colours");
        assertColor(0xFF800080, px[10 * 40 + 35], 2, "half red over the back layer's blue");

        back.vertexColors(null);
        front.wireframe(true);
        scene.draw(gl, 0, 0, 40, 20, new RenderStyle().wireframeColor(0xFFFFFFFF));
        px = read(40, 20);
        assertColor(0xFF0000FF, px[10 * 40 + 35], 0, "no colours: the picture");
        assertTrue(Arrays.stream(px, 0, 40 * 20).anyMatch(c -> (c & 0xFFFFFF) == 0xFFFFFF), "the front layer's edges drawn in white");
        int whiteRight = 0;
        for (int y = 0; y < 20; y++) {
            for (int x = 22; x < 40; x++) {
                whiteRight += (px[y * 40 + x] & 0xFFFFFF) == 0xFFFFFF ? 1 : 0;
            }
        }
        assertTrue(whiteRight == 0, "only the front layer's (on x 0..20): " + whiteRight + " white pixels right of it");

        back.vertexColors(new float[3]);
        assertThrows(IllegalArgumentException.class, () -> scene.draw(gl, 0, 0, 40, 20, new RenderStyle()),
                "colours must fit the layer's mesh");
        GlSupport.checkError(gl, "after drawing layer overlays");
        scene.dispose(gl);
    }

    private int[] read(int w, int h) {
        return GlTestSupport.readStraightArgb(gl, w, h);
    }

    /** The mesh's rest positions squeezed into the left half of the picture (x halved). */
    private static float[] leftHalf(CanvasMesh whole) {
        float[] left = whole.restPositions().clone();
        for (int i = 0; i < left.length; i += 2) {
            left[i] *= 0.5f;
        }
        return left;
    }
}
