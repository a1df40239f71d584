package org.posegen.mesh;

/**
 * The canvas: a planar triangle mesh over the picture, textured with it. All arrays are flat:
 * positions and rest positions hold x, y per vertex in picture pixels (origin top-left, y down),
 * uvs hold u, v per vertex (0..1 over the picture, v = 0 at the top row), triangles hold three
 * vertex indices each. The arrays are owned by the mesh; {@link #positions()} is the one mutable
 * array (the deformed vertices) and is written by skinning.
 */
public final class CanvasMesh {
    private final int pictureWidth;
    private final int pictureHeight;
    private final int columns;
    private final int rows;
    private final float[] restPositions;
    private final float[] positions;
    private final float[] uvs;
    private final int[] triangles;
    private final int[] gridIndex;

    CanvasMesh(int pictureWidth, int pictureHeight, int columns, int rows,
               float[] restPositions, float[] uvs, int[] triangles, int[] gridIndex) {
        this.pictureWidth = pictureWidth;
        this.pictureHeight = pictureHeight;
        this.columns = columns;
        this.rows = rows;
        this.restPositions = restPositions;
        this.positions = restPositions.clone();
        this.uvs = uvs;
        this.triangles = triangles;
        this.gridIndex = gridIndex;
    }

    /** Width of the picture the canvas covers, in pixels. */
    public int pictureWidth() {
        return pictureWidth;
    }

    /** Height of the picture the canvas covers, in pixels. */
    public int pictureHeight() {
        return pictureHeight;
    }

    /** Number of grid squares across (before trimming). */
    public int columns() {
        return columns;
    }

    /** Number of grid squares down (before trimming). */
    public int rows() {
        return rows;
    }

    public int vertexCount() {
        return restPositions.length / 2;
    }

    public int triangleCount() {
        return triangles.length / 3;
    }

    /** Rest positions, x y per vertex, in picture pixels; do not modify. */
    public float[] restPositions() {
        return restPositions;
    }

    /** Deformed positions, x y per vertex, in picture pixels; written by skinning. */
    public float[] positions() {
        return positions;
    }

    /** Texture coordinates, u v per vertex; do not modify. */
    public float[] uvs() {
        return uvs;
    }

    /** Vertex indices, three per triangle; do not modify. */
    public int[] triangles() {
        return triangles;
    }

    /**
     * For each vertex, its index in the untrimmed grid, {@code row * (columns + 1) + column}; do not
     * modify.
     */
    public int[] gridIndex() {
        return gridIndex;
    }

    /** Copies the rest positions back into the deformed positions. */
    public void resetToRest() {
        System.arraycopy(restPositions, 0, positions, 0, positions.length);
    }
}
