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

    /** Most vertices a canvas may have (about 4 million: a 2048 x 2048 grid). */
    public static final long MAX_VERTICES = 1L << 22;

    /**
     * Grid columns (or rows) for a picture side and cell size: the nearest whole count, at least 1.
     *
     * @throws IllegalArgumentException for a cell size that is not a positive finite number, or so
     *                                  small that the grid would exceed {@link #MAX_VERTICES}
     */
    public static int columnsFor(int pictureSide, double cell) {
        if (!(cell > 0) || Double.isInfinite(cell)) {
            throw new IllegalArgumentException("cell size must be a positive number of pixels, got " + cell);
        }
        double n = Math.max(1, Math.rint(pictureSide / cell));
        if (n + 1 > MAX_VERTICES) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "cell size %s px is too small: a side of %d px would need %s squares, more than %d vertices",
                    cell, pictureSide, count(n), MAX_VERTICES));
        }
        return (int) n;
    }

    private static IllegalArgumentException tooFine(double cell, double columns, double rows) {
        return new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                "cell size %s px is too small for this picture: %s x %s squares, more than %d vertices",
                cell, count(columns), count(rows), MAX_VERTICES));
    }

    /** A count for messages: exact when modest, else in scientific notation (never hundreds of digits). */
    private static String count(double n) {
        return n < 1e12 ? String.format(java.util.Locale.ROOT, "%.0f", n) : String.format(java.util.Locale.ROOT, "%.2e", n);
    }

    /**
     * Builds a canvas with squares of about {@code cell} pixels.
     *
     * @param alphaMask picture alpha, {@code width * height} values row by row (0 = transparent),
     *                  or null to keep every square
     */
    public static CanvasMesh build(int width, int height, double cell, byte[] alphaMask) {
        checkGrid(width, height, cell);
        return build(width, height, columnsFor(width, cell), columnsFor(height, cell), alphaMask);
    }

    /**
     * The canvas of a picture, the one way every part of Posegen meshes one: squares of about
     * {@code cell} pixels, trimmed by the picture's alpha when {@code trim}. The same picture and
     * arguments give the same vertices in the same order.
     *
     * @param alphaMask the picture's {@link AlphaMask}, or null to compute it when trimming
     * @throws IllegalArgumentException for a bad cell size, or a picture so transparent that no square is kept
     */
    public static CanvasMesh forPicture(java.awt.image.BufferedImage argb, byte[] alphaMask, double cell, boolean trim) {
        byte[] mask = !trim ? null : alphaMask != null ? alphaMask : AlphaMask.of(argb);
        CanvasMesh mesh = build(argb.getWidth(), argb.getHeight(), cell, mask);
        if (mesh.vertexCount() == 0) {
            throw new IllegalArgumentException("the picture is fully transparent: nothing to mesh");
        }
        return mesh;
    }

    /** Checks that a cell size gives a grid of at most {@link #MAX_VERTICES} vertices over the picture. */
    public static void checkGrid(int width, int height, double cell) {
        int c = columnsFor(width, cell), r = columnsFor(height, cell);
        if ((long) (c + 1) * (r + 1) > MAX_VERTICES) {
            throw tooFine(cell, c, r);
        }
    }

    /**
     * Builds a canvas of {@code columns x rows} squares over a {@code width x height} picture.
     * With an alpha mask, squares whose part of the picture (grown by one pixel for the texture
     * filter) is fully transparent are dropped, and vertices no triangle uses are removed.
     */
    public static CanvasMesh build(int width, int height, int columns, int rows, byte[] alphaMask) {
        if (alphaMask != null && alphaMask.length != (long) width * height) {
            throw new IllegalArgumentException("alpha mask has " + alphaMask.length + " values, needs " + (long) width * height);
        }
        return build(width, height, columns, rows, alphaMask, 0, 0, width, height);
    }

    /**
     * Like {@link #build(int, int, int, int, byte[])} with a mask of the whole picture that is the
     * given alpha inside the box ({@code maskX}, {@code maskY}, {@code maskWidth} x {@code maskHeight}
     * pixels, row by row) and transparent outside it: the same vertices in the same order, the same
     * triangles, in time and memory of the squares over the box (a body part's canvas over its own box).
     *
     * @param alphaMask the box's alpha, {@code maskWidth * maskHeight} values (0 = transparent), or null to keep every square
     */
    public static CanvasMesh build(int width, int height, int columns, int rows, byte[] alphaMask,
                                   int maskX, int maskY, int maskWidth, int maskHeight) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("picture size must be positive, got " + width + "x" + height);
        }
        if (columns <= 0 || rows <= 0) {
            throw new IllegalArgumentException("grid must have at least one square, got " + columns + "x" + rows);
        }
        if ((long) (columns + 1) * (rows + 1) > MAX_VERTICES) {
            throw new IllegalArgumentException("grid of " + columns + "x" + rows + " squares has more than "
                    + MAX_VERTICES + " vertices");
        }
        if (alphaMask != null && (maskX < 0 || maskY < 0 || maskWidth < 0 || maskHeight < 0
                || maskX + maskWidth > width || maskY + maskHeight > height || alphaMask.length != maskWidth * maskHeight)) {
            throw new IllegalArgumentException("alpha mask of " + alphaMask.length + " values for a box " + maskWidth + "x"
                    + maskHeight + " at " + maskX + "," + maskY + " does not fit a " + width + "x" + height + " picture");
        }
        int stride = columns + 1;
        // the squares that may be kept: all without a mask, else those whose grown block meets the box
        int c0 = 0, c1 = columns, r0 = 0, r1 = rows;
        if (alphaMask != null) {
            c0 = Math.max(0, (int) Math.floor((double) (maskX - 1) * columns / width) - 1);
            c1 = Math.min(columns, (int) Math.ceil((double) (maskX + maskWidth + 1) * columns / width) + 1);
            r0 = Math.max(0, (int) Math.floor((double) (maskY - 1) * rows / height) - 1);
            r1 = Math.min(rows, (int) Math.ceil((double) (maskY + maskHeight + 1) * rows / height) + 1);
            if (maskWidth == 0 || maskHeight == 0) {
                c1 = c0;
                r1 = r0;
            }
        }
        int wc = c1 - c0, wr = r1 - r0, ws = wc + 1; // the window of squares, and its vertex stride
        boolean[] keep = alphaMask == null ? null
                : opaqueSquares(width, height, columns, rows, alphaMask, maskX, maskY, maskWidth, maskHeight, c0, r0, wc, wr);

        // Vertex numbering: untrimmed = grid index; trimmed = used vertices in grid order.
        int windowVertices = ws * (wr + 1);
        int[] remap = new int[windowVertices];
        int vertexCount;
        int squareCount;
        if (keep == null) {
            for (int i = 0; i < windowVertices; i++) {
                remap[i] = i;
            }
            vertexCount = windowVertices;
            squareCount = columns * rows;
        } else {
            boolean[] used = new boolean[windowVertices];
            squareCount = 0;
            for (int r = 0; r < wr; r++) {
                for (int c = 0; c < wc; c++) {
                    if (keep[r * wc + c]) {
                        int tl = r * ws + c;
                        used[tl] = used[tl + 1] = used[tl + ws] = used[tl + ws + 1] = true;
                        squareCount++;
                    }
                }
            }
            vertexCount = 0;
            for (int i = 0; i < windowVertices; i++) {
                remap[i] = used[i] ? vertexCount++ : -1;
            }
        }

        float[] rest = new float[vertexCount * 2];
        float[] uv = new float[vertexCount * 2];
        int[] gridIndex = new int[vertexCount];
        for (int r = r0; r <= r1; r++) {
            float v = (float) r / rows;
            float y = (float) ((double) r * height / rows);
            for (int c = c0; c <= c1; c++) {
                int k = remap[(r - r0) * ws + c - c0];
                if (k < 0) {
                    continue;
                }
                float u = (float) c / columns;
                rest[2 * k] = (float) ((double) c * width / columns);
                rest[2 * k + 1] = y;
                uv[2 * k] = u;
                uv[2 * k + 1] = v;
                gridIndex[k] = r * stride + c;
            }
        }

        int[] tris = new int[squareCount * 6];
        int t = 0;
        for (int r = 0; r < wr; r++) {
            for (int c = 0; c < wc; c++) {
                if (keep != null && !keep[r * wc + c]) {
                    continue;
                }
                int tl = r * ws + c;
                int a = remap[tl], b = remap[tl + 1], d = remap[tl + ws], e = remap[tl + ws + 1];
                // upper-right triangle: TL, BR, TR; lower-left triangle: TL, BL, BR
                tris[t++] = a; tris[t++] = e; tris[t++] = b;
                tris[t++] = a; tris[t++] = d; tris[t++] = e;
            }
        }
        return new CanvasMesh(width, height, columns, rows, rest, uv, tris, gridIndex);
    }

    /**
     * Which squares of the window ({@code wc x wr} squares from square ({@code c0}, {@code r0})) touch
     * a pixel of the mask box with alpha above 0, via a summed-area table of the box's opaque pixels.
     */
    private static boolean[] opaqueSquares(int width, int height, int columns, int rows, byte[] alpha,
                                           int mx, int my, int mw, int mh, int c0, int r0, int wc, int wr) {
        int sw = mw + 1;
        int[] sat = new int[sw * (mh + 1)];
        for (int y = 0; y < mh; y++) {
            int rowSum = 0;
            int src = y * mw;
            int dst = (y + 1) * sw + 1;
            for (int x = 0; x < mw; x++) {
                rowSum += alpha[src + x] != 0 ? 1 : 0;
                sat[dst + x] = sat[dst + x - sw] + rowSum;
            }
        }
        boolean[] keep = new boolean[wc * wr];
        for (int r = 0; r < wr; r++) {
            int y0 = Math.max(0, (int) Math.floor((double) (r0 + r) * height / rows) - 1);
            int y1 = Math.min(height, (int) Math.ceil((double) (r0 + r + 1) * height / rows) + 1);
            y0 = Math.min(mh, Math.max(0, y0 - my));
            y1 = Math.min(mh, Math.max(0, y1 - my));
            for (int c = 0; c < wc; c++) {
                int x0 = Math.max(0, (int) Math.floor((double) (c0 + c) * width / columns) - 1);
                int x1 = Math.min(width, (int) Math.ceil((double) (c0 + c + 1) * width / columns) + 1);
                x0 = Math.min(mw, Math.max(0, x0 - mx));
                x1 = Math.min(mw, Math.max(0, x1 - mx));
                int sum = sat[y1 * sw + x1] - sat[y0 * sw + x1] - sat[y1 * sw + x0] + sat[y0 * sw + x0];
                keep[r * wc + c] = sum > 0;
            }
        }
        return keep;
    }
}
