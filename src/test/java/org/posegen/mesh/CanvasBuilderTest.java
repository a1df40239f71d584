package org.posegen.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;

import org.junit.jupiter.api.Test;

class CanvasBuilderTest {
    @Test
    void aPictureIsMeshedTheSameWayWithOrWithoutAGivenMaskAndRefusedWhenEmpty() {
        java.awt.image.BufferedImage pic = new java.awt.image.BufferedImage(40, 30, java.awt.image.BufferedImage.TYPE_INT_ARGB);
        for (int y = 5; y < 15; y++) {
            for (int x = 10; x < 20; x++) {
                pic.setRGB(x, y, 0xFF336699);
            }
        }
        byte[] mask = AlphaMask.of(pic);
        assertEquals((byte) 0xFF, mask[5 * 40 + 10]);
        assertEquals(0, mask[0]);
        CanvasMesh a = CanvasBuilder.forPicture(pic, null, 5, true);
        CanvasMesh b = CanvasBuilder.forPicture(pic, mask, 5, true);
        assertTrue(java.util.Arrays.equals(a.restPositions(), b.restPositions()), "same vertices in the same order");
        assertTrue(a.vertexCount() < CanvasBuilder.forPicture(pic, null, 5, false).vertexCount(), "trimmed");
        assertEquals(9 * 7, CanvasBuilder.forPicture(pic, mask, 5, false).vertexCount(), "untrimmed: the whole grid");
        java.awt.image.BufferedImage empty = new java.awt.image.BufferedImage(8, 8, java.awt.image.BufferedImage.TYPE_INT_ARGB);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> CanvasBuilder.forPicture(empty, null, 4, true))
                .getMessage().contains("fully transparent"));
    }


    @Test
    void untrimmedGridHasTheThesisCounts() {
        CanvasMesh m = CanvasBuilder.build(640, 480, 82, 61, null);
        assertEquals(83 * 62, m.vertexCount());
        assertEquals(2 * 82 * 61, m.triangleCount());
        assertEquals(10004, m.triangleCount());
        CanvasMesh big = CanvasBuilder.build(640, 480, 320, 240, null);
        assertEquals(321 * 241, big.vertexCount());
        assertEquals(153600, big.triangleCount());
    }

    @Test
    void uvCornersAndPositionsSpanThePicture() {
        CanvasMesh m = CanvasBuilder.build(300, 170, 3, 2, null);
        float[] uv = m.uvs();
        float[] p = m.restPositions();
        int last = m.vertexCount() - 1;
        assertEquals(0f, uv[0]);
        assertEquals(0f, uv[1]);
        assertEquals(1f, uv[2 * last]);
        assertEquals(1f, uv[2 * last + 1]);
        assertEquals(300f, p[2 * last]);
        assertEquals(170f, p[2 * last + 1]);
        // top-right corner is vertex 3: u = 1, v = 0 (v = 0 is the picture's top row)
        assertEquals(1f, uv[6]);
        assertEquals(0f, uv[7]);
    }

    @Test
    void nonFourThreePictureIsNotDistorted() {
        // uv and position must map linearly with the picture's own size: u = x / width, v = y / height
        CanvasMesh m = CanvasBuilder.build(300, 170, 10.0, null);
        float[] uv = m.uvs();
        float[] p = m.restPositions();
        for (int v = 0; v < m.vertexCount(); v++) {
            assertEquals(p[2 * v] / 300f, uv[2 * v], 1e-6);
            assertEquals(p[2 * v + 1] / 170f, uv[2 * v + 1], 1e-6);
        }
        // squares are near square in pixels: the cell size, not a fixed grid, decides the counts
        assertEquals(30, m.columns());
        assertEquals(17, m.rows());
    }

    @Test
    void eachSquareSplitsFromUpperLeftToLowerRight() {
        CanvasMesh m = CanvasBuilder.build(10, 10, 1, 1, null);
        int[] t = m.triangles();
        // vertices: 0 TL, 1 TR, 2 BL, 3 BR; both triangles share the diagonal 0-3
        Set<Integer> a = Set.of(t[0], t[1], t[2]);
        Set<Integer> b = Set.of(t[3], t[4], t[5]);
        assertEquals(Set.of(0, 3, 1), a);
        assertEquals(Set.of(0, 2, 3), b);
    }

    @Test
    void neighbouringSquaresShareVertices() {
        CanvasMesh m = CanvasBuilder.build(40, 30, 4, 3, null);
        Set<String> seen = new HashSet<>();
        float[] p = m.restPositions();
        for (int v = 0; v < m.vertexCount(); v++) {
            assertTrue(seen.add(p[2 * v] + "," + p[2 * v + 1]), "duplicate vertex " + v);
        }
    }

    @Test
    void trimmingDropsFullyTransparentSquaresOnly() {
        int w = 100, h = 100;
        byte[] alpha = new byte[w * h];
        // one opaque 10x10 block at x 40..49, y 40..49, plus a single faint pixel at (95, 5)
        for (int y = 40; y < 50; y++) {
            for (int x = 40; x < 50; x++) {
                alpha[y * w + x] = (byte) 255;
            }
        }
        alpha[5 * w + 95] = 1;
        CanvasMesh m = CanvasBuilder.build(w, h, 10, 10, alpha);
        CanvasMesh full = CanvasBuilder.build(w, h, 10, 10, null);
        assertTrue(m.triangleCount() < full.triangleCount() / 4, "most squares are transparent");
        // every pixel with alpha > 0 lies in a kept square
        float[] p = m.restPositions();
        int[] t = m.triangles();
        boolean[] covered = new boolean[w * h];
        for (int i = 0; i < t.length; i += 3) {
            float minX = Math.min(p[2 * t[i]], Math.min(p[2 * t[i + 1]], p[2 * t[i + 2]]));
            float minY = Math.min(p[2 * t[i] + 1], Math.min(p[2 * t[i + 1] + 1], p[2 * t[i + 2] + 1]));
            for (int y = (int) minY; y < minY + 10; y++) {
                for (int x = (int) minX; x < minX + 10; x++) {
                    covered[y * w + x] = true;
                }
            }
        }
        for (int i = 0; i < w * h; i++) {
            if (alpha[i] != 0) {
                assertTrue(covered[i], "opaque pixel " + (i % w) + "," + (i / w) + " lost");
            }
        }
        // a square far from anything opaque is gone
        assertFalse(covered[15 * w + 15]);
        // no unused vertices remain
        boolean[] used = new boolean[m.vertexCount()];
        for (int i : t) {
            used[i] = true;
        }
        for (boolean u : used) {
            assertTrue(u);
        }
        // uv and rest positions still agree after compaction
        for (int v = 0; v < m.vertexCount(); v++) {
            assertEquals(p[2 * v] / w, m.uvs()[2 * v], 1e-6);
        }
    }

    @Test
    void aMaskOverABoxMeshesAsTheWholePicturesMaskTransparentOutsideIt() {
        java.util.Random random = new java.util.Random(7);
        for (int trial = 0; trial < 40; trial++) {
            int w = 20 + random.nextInt(200), h = 20 + random.nextInt(200);
            int columns = 1 + random.nextInt(Math.max(1, w / 3)), rows = 1 + random.nextInt(Math.max(1, h / 3));
            int bx = random.nextInt(w), by = random.nextInt(h);
            int bw = random.nextInt(w - bx + 1), bh = random.nextInt(h - by + 1);
            byte[] box = new byte[bw * bh], whole = new byte[w * h];
            for (int y = 0; y < bh; y++) {
                for (int x = 0; x < bw; x++) {
                    if (random.nextInt(9) == 0) { // sparse, so some squares are dropped and others kept
                        box[y * bw + x] = (byte) (1 + random.nextInt(255));
                        whole[(by + y) * w + bx + x] = box[y * bw + x];
                    }
                }
            }
            CanvasMesh a = CanvasBuilder.build(w, h, columns, rows, whole);
            CanvasMesh b = CanvasBuilder.build(w, h, columns, rows, box, bx, by, bw, bh);
            String what = w + "x" + h + " grid " + columns + "x" + rows + " box " + bw + "x" + bh + " at " + bx + "," + by;
            assertTrue(java.util.Arrays.equals(a.restPositions(), b.restPositions()), what + ": positions");
            assertTrue(java.util.Arrays.equals(a.uvs(), b.uvs()), what + ": uvs");
            assertTrue(java.util.Arrays.equals(a.triangles(), b.triangles()), what + ": triangles");
            assertTrue(java.util.Arrays.equals(a.gridIndex(), b.gridIndex()), what + ": grid indices");
        }
    }

    @Test
    void badArgumentsAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> CanvasBuilder.build(0, 10, 1, 1, null));
        assertThrows(IllegalArgumentException.class, () -> CanvasBuilder.build(10, 10, 0, 1, null));
        assertThrows(IllegalArgumentException.class, () -> CanvasBuilder.build(10, 10, 1, 1, new byte[3]));
        assertThrows(IllegalArgumentException.class, () -> CanvasBuilder.build(10, 10, -2.0, null));
    }
}
