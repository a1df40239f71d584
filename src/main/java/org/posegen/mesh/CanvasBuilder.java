package org.posegen.mesh;

/**
 * Builds the canvas grid in one pass with index arithmetic (no vertex search). Each grid square is
 * split into two triangles along its upper-left to lower-right diagonal; neighbouring squares share
 * vertices. The grid spans the picture exactly, so texture coordinates keep its aspect ratio.
 */
public final class CanvasBuilder {
    /** Default size of one grid square in picture pixels. */
    public static final double DEFAULT_CELL = 8;

    private CanvasBuilder() {
    }

    /** Grid columns for a picture width and cell size: the nearest whole count, at least 1. */
    public static int columnsFor(int pictureWidth, double cell) {
        if (!(cell > 0)) {
            throw new IllegalArgumentException("cell size must be positive, got " + cell);
        }
        return Math.max(1, (int) Math.round(pictureWidth / cell));
    }

    /**
     * Builds a canvas with squares of about {@code cell} pixels.
     *
     * @param alphaMask picture alpha, {@code width * height} values row by row (0 = transparent),
     *                  or null to keep every square
     */
    public static CanvasMesh build(int width, int height, double cell, byte[] alphaMask) {
        return build(width, height, columnsFor(width, cell), columnsFor(height, cell), alphaMask);
    }

    /**
     * Builds a canvas of {@code columns x rows} squares over a {@code width x height} picture.
     * With an alpha mask, squares whose part of the picture (grown by one pixel for the texture
     * filter) is fully transparent are dropped, and vertices no triangle uses are removed.
     */
    public static CanvasMesh build(int width, int height, int columns, int rows, byte[] alphaMask) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("picture size must be positive, got " + width + "x" + height);
        }
        if (columns <= 0 || rows <= 0) {
            throw new IllegalArgumentException("grid must have at least one square, got " + columns + "x" + rows);
        }
        if (alphaMask != null && alphaMask.length != width * height) {
            throw new IllegalArgumentException("alpha mask has " + alphaMask.length + " values, needs " + width * height);
        }
        int stride = columns + 1;
        int gridVertices = stride * (rows + 1);
        boolean[] keep = alphaMask == null ? null : opaqueSquares(width, height, columns, rows, alphaMask);

        // Vertex numbering: untrimmed = grid index; trimmed = used vertices in grid order.
        int[] remap = new int[gridVertices];
        int vertexCount;
        int squareCount;
        if (keep == null) {
            for (int i = 0; i < gridVertices; i++) {
                remap[i] = i;
            }
            vertexCount = gridVertices;
            squareCount = columns * rows;
        } else {
            boolean[] used = new boolean[gridVertices];
            squareCount = 0;
            for (int r = 0; r < rows; r++) {
                for (int c = 0; c < columns; c++) {
                    if (keep[r * columns + c]) {
                        int tl = r * stride + c;
                        used[tl] = used[tl + 1] = used[tl + stride] = used[tl + stride + 1] = true;
                        squareCount++;
                    }
                }
            }
            vertexCount = 0;
            for (int i = 0; i < gridVertices; i++) {
                remap[i] = used[i] ? vertexCount++ : -1;
            }
        }

        float[] rest = new float[vertexCount * 2];
        float[] uv = new float[vertexCount * 2];
        int[] gridIndex = new int[vertexCount];
        for (int r = 0; r <= rows; r++) {
            float v = (float) r / rows;
            float y = (float) ((double) r * height / rows);
            for (int c = 0; c <= columns; c++) {
                int g = r * stride + c;
                int k = remap[g];
                if (k < 0) {
                    continue;
                }
                float u = (float) c / columns;
                rest[2 * k] = (float) ((double) c * width / columns);
                rest[2 * k + 1] = y;
                uv[2 * k] = u;
                uv[2 * k + 1] = v;
                gridIndex[k] = g;
            }
        }

        int[] tris = new int[squareCount * 6];
        int t = 0;
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < columns; c++) {
                if (keep != null && !keep[r * columns + c]) {
                    continue;
                }
                int tl = r * stride + c;
                int a = remap[tl], b = remap[tl + 1], d = remap[tl + stride], e = remap[tl + stride + 1];
                // upper-right triangle: TL, BR, TR; lower-left triangle: TL, BL, BR
                tris[t++] = a; tris[t++] = e; tris[t++] = b;
                tris[t++] = a; tris[t++] = d; tris[t++] = e;
            }
        }
        return new CanvasMesh(width, height, columns, rows, rest, uv, tris, gridIndex);
    }

    /** Which squares touch a pixel with alpha above 0, via a summed-area table of the opaque pixels. */
    private static boolean[] opaqueSquares(int width, int height, int columns, int rows, byte[] alpha) {
        int sw = width + 1;
        int[] sat = new int[sw * (height + 1)];
        for (int y = 0; y < height; y++) {
            int rowSum = 0;
            int src = y * width;
            int dst = (y + 1) * sw + 1;
            for (int x = 0; x < width; x++) {
                rowSum += alpha[src + x] != 0 ? 1 : 0;
                sat[dst + x] = sat[dst + x - sw] + rowSum;
            }
        }
        boolean[] keep = new boolean[columns * rows];
        for (int r = 0; r < rows; r++) {
            int y0 = Math.max(0, (int) Math.floor((double) r * height / rows) - 1);
            int y1 = Math.min(height, (int) Math.ceil((double) (r + 1) * height / rows) + 1);
            for (int c = 0; c < columns; c++) {
                int x0 = Math.max(0, (int) Math.floor((double) c * width / columns) - 1);
                int x1 = Math.min(width, (int) Math.ceil((double) (c + 1) * width / columns) + 1);
                int sum = sat[y1 * sw + x1] - sat[y0 * sw + x1] - sat[y1 * sw + x0] + sat[y0 * sw + x0];
                keep[r * columns + c] = sum > 0;
            }
        }
        return keep;
    }
}
