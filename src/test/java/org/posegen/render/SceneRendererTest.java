package org.posegen.render;

import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.testutil.GlTestSupport;

import java.awt.image.BufferedImage;
import java.util.function.Consumer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.posegen.render.TestPictures.assertColor;

/**
 * SceneRenderer used the way the editor's GLJPanel will use it: as a GLEventListener on a JOGL
 * drawable (here a JOGL-managed offscreen FBO), with init/display/dispose called by JOGL.
 */
class SceneRendererTest {
    private GLOffscreenAutoDrawable drawable;

    @BeforeEach
    void createDrawable() {
        GlTestSupport.assumeGl();
        drawable = GLDrawableFactory.getFactory(GlSupport.profile())
                .createOffscreenAutoDrawable(null, GlSupport.offscreenCapabilities(), null, 100, 60);
    }

    @AfterEach
    void destroyDrawable() {
        if (drawable != null) {
            drawable.destroy();
        }
    }

    /** Runs {@code body} once inside display() with the context current; rethrows what it threw. */
    private void inDisplay(Consumer<GL3> body) {
        RuntimeException[] thrown = new RuntimeException[1];
        AssertionError[] failed = new AssertionError[1];
        GLEventListener listener = new GLEventListener() {
            @Override
            public void init(GLAutoDrawable d) {
            }

            @Override
            public void dispose(GLAutoDrawable d) {
            }

            @Override
            public void display(GLAutoDrawable d) {
                try {
                    body.accept(d.getGL().getGL3());
                } catch (RuntimeException e) {
                    thrown[0] = e;
                } catch (AssertionError e) {
                    failed[0] = e;
                }
            }

            @Override
            public void reshape(GLAutoDrawable d, int x, int y, int w, int h) {
            }
        };
        drawable.addGLEventListener(listener);
        try {
            drawable.display();
        } finally {
            drawable.removeGLEventListener(listener);
        }
        if (failed[0] != null) {
            throw failed[0];
        }
        if (thrown[0] != null) {
            throw thrown[0];
        }
    }

    /** Reads the current framebuffer as straight-alpha ARGB, top row first. */
    private static int[] read(GL3 gl, int w, int h) {
        return org.posegen.testutil.GlTestSupport.readStraightArgb(gl, w, h);
    }

    @Test
    void viewRectangleFillsTheViewport() {
        BufferedImage picture = TestPictures.quadrants(100, 60); // split at x = 50, y = 30
        CanvasMesh mesh = CanvasBuilder.build(100, 60, 10, null);
        SceneRenderer scene = new SceneRenderer();
        inDisplay(gl -> {
            scene.init(gl);
            scene.setMesh(gl, mesh);
            scene.setPicture(gl, picture);
            gl.glViewport(0, 0, 100, 60);
            scene.draw(gl, 25, 15, 50, 30, new RenderStyle()); // the middle half, zoomed 2x
            int[] px = read(gl, 100, 60);
            assertColor(0xFFFF0000, px[0], 0, "top-left shows picture (25,15): red");
            assertColor(0xFF00FF00, px[99], 0, "top-right shows picture (75,15): green");
            assertColor(0xFF0000FF, px[59 * 100], 0, "bottom-left shows picture (25,45): blue");
            assertEquals(0, px[59 * 100 + 99], "bottom-right shows the transparent quadrant");
            // the quadrant border x = 50 lands at output x = (50 - 25) * 2 = 50
            assertColor(0xFFFF0000, px[10 * 100 + 48], 0, "left of the border");
            assertColor(0xFF00FF00, px[10 * 100 + 51], 0, "right of the border");
            // and the border y = 30 at output y = (30 - 15) * 2 = 30
            assertColor(0xFFFF0000, px[28 * 100 + 10], 0, "above the border");
            assertColor(0xFF0000FF, px[31 * 100 + 10], 0, "below the border");
            scene.dispose(gl);
        });
    }

    @Test
    void updatePositionsMovesTheMeshWithoutANewSetMesh() {
        BufferedImage picture = TestPictures.flat(100, 60, 0xFF336699);
        CanvasMesh mesh = CanvasBuilder.build(100, 60, 10, null);
        SceneRenderer scene = new SceneRenderer();
        inDisplay(gl -> {
            scene.init(gl);
            scene.setMesh(gl, mesh);
            scene.setPicture(gl, picture);
            gl.glViewport(0, 0, 100, 60);
            float[] moved = mesh.restPositions().clone();
            for (int i = 0; i < moved.length; i += 2) {
                moved[i] = moved[i] * 0.5f; // squash to the left half
            }
            scene.updatePositions(gl, moved);
            scene.draw(gl, 0, 0, 100, 60, new RenderStyle());
            int[] px = read(gl, 100, 60);
            assertColor(0xFF336699, px[30 * 100 + 20], 0, "left half covered");
            assertEquals(0, px[30 * 100 + 70], "right half empty");
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> scene.updatePositions(gl, new float[4]));
            assertTrue(e.getMessage().contains("needs " + 2 * mesh.vertexCount()), e.getMessage());
            scene.dispose(gl);
        });
    }

    @Test
    void brushCircleIsAnOutlineOfItsRadiusInPicturePixels() {
        SceneRenderer scene = new SceneRenderer();
        RenderStyle style = new RenderStyle().background(0xFF808080).brushCircle(50, 30, 20, 0xFFFFFFFF);
        inDisplay(gl -> {
            scene.init(gl);
            gl.glViewport(0, 0, 100, 60);
            scene.draw(gl, 0, 0, 100, 60, style); // 1 output pixel per picture pixel
            int[] px = read(gl, 100, 60);
            for (int[] p : new int[][] {{70, 30}, {30, 30}, {50, 10}, {50, 50}, {64, 16}}) {
                assertTrue(brightest(px, p[0], p[1]) > 230, "white line on the circle near " + p[0] + "," + p[1]);
            }
            StringBuilder row = new StringBuilder();
            int dark = 255;
            for (int x = 66; x <= 75; x++) {
                row.append(brightness(px[30 * 100 + x])).append(' ');
                dark = Math.min(dark, darkest(px, x, 30));
            }
            assertTrue(dark < 80, "a dark line just outside it: " + row);
            assertColor(0xFF808080, px[30 * 100 + 50], 0, "the inside is not filled");
            assertColor(0xFF808080, px[30 * 100 + 60], 0, "the inside is not filled");
            assertColor(0xFF808080, px[5 * 100 + 5], 0, "outside");

            scene.draw(gl, 25, 15, 50, 30, style); // zoomed 2x about the centre: radius 40 output px
            px = read(gl, 100, 60);
            assertTrue(brightest(px, 90, 30) > 230 && brightest(px, 10, 30) > 230, "the circle follows zoom");
            assertColor(0xFF808080, px[30 * 100 + 70], 0, "not at the unzoomed radius");

            scene.draw(gl, 0, 0, 100, 60, style.copy().noBrushCircle());
            px = read(gl, 100, 60);
            assertColor(0xFF808080, px[30 * 100 + 70], 0, "no circle once cleared");
            GlSupport.checkError(gl, "after drawing brush circles");
            scene.dispose(gl);
        });
    }

    /** The largest channel mean (brightness, 0..255) in the 3 x 3 pixels around (x, y). */
    private static int brightest(int[] px, int x, int y) {
        int best = 0;
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                best = Math.max(best, brightness(px[(y + dy) * 100 + x + dx]));
            }
        }
        return best;
    }

    private static int darkest(int[] px, int x, int y) {
        int best = 255;
        for (int dy = -1; dy <= 1; dy++) {
            best = Math.min(best, brightness(px[(y + dy) * 100 + x]));
        }
        return best;
    }

    private static int brightness(int argb) {
        return (((argb >> 16) & 0xFF) + ((argb >> 8) & 0xFF) + (argb & 0xFF)) / 3;
    }

    @Test
    void backgroundColourIsClearedPremultiplied() {
        SceneRenderer scene = new SceneRenderer();
        inDisplay(gl -> {
            scene.init(gl);
            gl.glViewport(0, 0, 100, 60);
            scene.draw(gl, 0, 0, 100, 60, new RenderStyle().background(0x80FF0000));
            int[] px = read(gl, 100, 60);
            assertColor(0x80FF0000, px[0], 2, "half transparent red background");
            scene.draw(gl, 0, 0, 100, 60, new RenderStyle());
            assertEquals(0, read(gl, 100, 60)[0], "default background is transparent");
            scene.dispose(gl);
        });
    }

    @Test
    void disposeDeletesEveryGlName() {
        BufferedImage picture = TestPictures.character(100, 60);
        CanvasMesh mesh = CanvasBuilder.build(100, 60, 10, null);
        SceneRenderer scene = new SceneRenderer();
        inDisplay(gl -> {
            boolean[][] before = liveNames(gl);
            scene.init(gl);
            scene.setMesh(gl, mesh);
            scene.setPicture(gl, picture);
            gl.glViewport(0, 0, 100, 60);
            scene.draw(gl, 0, 0, 100, 60, new RenderStyle().showBones(true).showWireframe(true)
                    .boneSegments(new float[] {10, 10, 90, 50}).controlPoints(new float[] {50, 30}));
            boolean[][] during = liveNames(gl);
            assertTrue(count(during) >= count(before) + 2 + 3 + 6 + 1, "programs, VAOs, buffers, texture created");
            scene.dispose(gl);
            assertFalse(scene.isInitialized());
            boolean[][] after = liveNames(gl);
            String[] kinds = {"buffer", "vertex array", "texture", "program"};
            for (int k = 0; k < kinds.length; k++) {
                for (int name = 0; name < after[k].length; name++) {
                    if (after[k][name] && !before[k][name]) {
                        fail(kinds[k] + " " + name + " still exists after dispose");
                    }
                }
            }
            scene.dispose(gl); // twice is harmless
            scene.init(gl);    // and it can start again
            scene.dispose(gl);
        });
    }

    @Test
    void lifeCycleIsChecked() {
        SceneRenderer scene = new SceneRenderer();
        inDisplay(gl -> {
            assertThrows(IllegalStateException.class, () -> scene.setMesh(gl, null));
            assertThrows(IllegalStateException.class, () -> scene.draw(gl, 0, 0, 1, 1, new RenderStyle()));
            scene.init(gl);
            assertThrows(IllegalStateException.class, () -> scene.init(gl));
            assertThrows(IllegalArgumentException.class, () -> scene.draw(gl, 0, 0, 0, 1, new RenderStyle()));
            assertThrows(IllegalStateException.class, () -> scene.setTriangleOrder(gl, new int[] {0}));
            BufferedImage huge = new BufferedImage(scene.maxTextureSize() + 1, 1, BufferedImage.TYPE_INT_ARGB);
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> scene.setPicture(gl, huge));
            assertTrue(e.getMessage().contains("maximum texture size"), e.getMessage());
            GlSupport.checkError(gl, "after rejected calls");
            scene.dispose(gl);
        });
    }

    private static final int MAX_NAME = 64;

    /** Which names 1..63 are live buffers, vertex arrays, textures, programs. */
    private static boolean[][] liveNames(GL3 gl) {
        boolean[][] live = new boolean[4][MAX_NAME];
        for (int i = 1; i < MAX_NAME; i++) {
            live[0][i] = gl.glIsBuffer(i);
            live[1][i] = gl.glIsVertexArray(i);
            live[2][i] = gl.glIsTexture(i);
            live[3][i] = gl.glIsProgram(i);
        }
        return live;
    }

    private static int count(boolean[][] live) {
        int n = 0;
        for (boolean[] kind : live) {
            for (boolean b : kind) {
                n += b ? 1 : 0;
            }
        }
        return n;
    }
}
