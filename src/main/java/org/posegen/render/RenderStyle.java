package org.posegen.render;

/**
 * What {@link SceneRenderer#draw} shows and how. A small mutable value: setters return
 * {@code this}, only {@link #copy()} allocates. Arrays are referenced, not copied; they are read
 * at draw time, so a caller may refill them between frames without calling a setter again.
 *
 * <p>Colours are {@code 0xAARRGGBB} ints with straight (non-premultiplied) alpha. Coordinates
 * are picture pixels (origin top-left, y down); sizes marked "px" are output pixels and do not
 * change with zoom.
 */
public final class RenderStyle {
    /** Default wireframe colour: translucent cyan. */
    public static final int DEFAULT_WIREFRAME_COLOR = 0xA000B4FF;
    /** Default bone colour: blue. */
    public static final int DEFAULT_BONE_COLOR = 0xFF2F6BFF;
    /** Default colour of the selected bone: orange. */
    public static final int DEFAULT_SELECTED_BONE_COLOR = 0xFFFF9A1F;
    /** Default control point colour: yellow. */
    public static final int DEFAULT_CONTROL_POINT_COLOR = 0xFFFFE03A;
    /** Colour of a control point to check (a joint an automatic fit is unsure of): red. */
    public static final int WARNING_CONTROL_POINT_COLOR = 0xFFFF3B3B;

    private boolean showPicture = true;
    private float pictureOpacity = 1f;
    private boolean showWireframe;
    private int wireframeColor = DEFAULT_WIREFRAME_COLOR;
    private boolean showBones;
    private float[] boneSegments;
    private int selectedBone = -1;
    private int boneColor = DEFAULT_BONE_COLOR;
    private int selectedBoneColor = DEFAULT_SELECTED_BONE_COLOR;
    private float boneFillAlpha = 0.4f;
    private float[] controlPoints;
    private int controlPointColor = DEFAULT_CONTROL_POINT_COLOR;
    private int[] controlPointColors;
    private float controlPointSizePx = 7f;
    private float[] vertexColors;
    private int background;
    private float brushX;
    private float brushY;
    private float brushRadius;
    private int brushColor;

    /** A style that shows the picture only, on a transparent background. */
    public RenderStyle() {
    }

    /** A new style with the same settings, sharing the same arrays. */
    public RenderStyle copy() {
        RenderStyle c = new RenderStyle();
        c.showPicture = showPicture;
        c.pictureOpacity = pictureOpacity;
        c.showWireframe = showWireframe;
        c.wireframeColor = wireframeColor;
        c.showBones = showBones;
        c.boneSegments = boneSegments;
        c.selectedBone = selectedBone;
        c.boneColor = boneColor;
        c.selectedBoneColor = selectedBoneColor;
        c.boneFillAlpha = boneFillAlpha;
        c.controlPoints = controlPoints;
        c.controlPointColor = controlPointColor;
        c.controlPointColors = controlPointColors;
        c.controlPointSizePx = controlPointSizePx;
        c.vertexColors = vertexColors;
        c.background = background;
        c.brushX = brushX;
        c.brushY = brushY;
        c.brushRadius = brushRadius;
        c.brushColor = brushColor;
        return c;
    }

    /** Whether the textured mesh is drawn (default true). */
    public boolean showPicture() {
        return showPicture;
    }

    public RenderStyle showPicture(boolean show) {
        this.showPicture = show;
        return this;
    }

    /** Opacity the picture is drawn with, 0..1 (default 1). */
    public float pictureOpacity() {
        return pictureOpacity;
    }

    public RenderStyle pictureOpacity(float opacity) {
        if (!(opacity >= 0f && opacity <= 1f)) {
            throw new IllegalArgumentException("picture opacity must be in 0..1, got " + opacity);
        }
        this.pictureOpacity = opacity;
        return this;
    }

    /** Whether the triangle edges are drawn as 1 px lines (default false). */
    public boolean showWireframe() {
        return showWireframe;
    }

    public RenderStyle showWireframe(boolean show) {
        this.showWireframe = show;
        return this;
    }

    /** Wireframe colour, {@code 0xAARRGGBB}. */
    public int wireframeColor() {
        return wireframeColor;
    }

    public RenderStyle wireframeColor(int argb) {
        this.wireframeColor = argb;
        return this;
    }

    /** Whether the bones in {@link #boneSegments()} are drawn (default false). */
    public boolean showBones() {
        return showBones;
    }

    public RenderStyle showBones(boolean show) {
        this.showBones = show;
        return this;
    }

    /** Bones as segments, {@code x0 y0 x1 y1} per bone (start, end) in picture pixels; may be null. */
    public float[] boneSegments() {
        return boneSegments;
    }

    /**
     * Sets the bone segments (referenced, not copied).
     *
     * @param segments {@code x0 y0 x1 y1} per bone in picture pixels, or null for none
     */
    public RenderStyle boneSegments(float[] segments) {
        if (segments != null && segments.length % 4 != 0) {
            throw new IllegalArgumentException("bone segments have " + segments.length
                    + " floats, needs a multiple of 4 (x0 y0 x1 y1 per bone)");
        }
        this.boneSegments = segments;
        return this;
    }

    /** Index of the highlighted bone in {@link #boneSegments()}, or -1 for none (default). */
    public int selectedBone() {
        return selectedBone;
    }

    public RenderStyle selectedBone(int bone) {
        if (bone < -1) {
            throw new IllegalArgumentException("selected bone must be -1 or an index, got " + bone);
        }
        this.selectedBone = bone;
        return this;
    }

    /** Bone outline colour, {@code 0xAARRGGBB}; the fill uses it with {@link #boneFillAlpha()}. */
    public int boneColor() {
        return boneColor;
    }

    public RenderStyle boneColor(int argb) {
        this.boneColor = argb;
        return this;
    }

    /** Colour of the selected bone, {@code 0xAARRGGBB}. */
    public int selectedBoneColor() {
        return selectedBoneColor;
    }

    public RenderStyle selectedBoneColor(int argb) {
        this.selectedBoneColor = argb;
        return this;
    }

    /** Alpha factor of a bone's fill relative to its outline, 0..1 (default 0.4). */
    public float boneFillAlpha() {
        return boneFillAlpha;
    }

    public RenderStyle boneFillAlpha(float alpha) {
        if (!(alpha >= 0f && alpha <= 1f)) {
            throw new IllegalArgumentException("bone fill alpha must be in 0..1, got " + alpha);
        }
        this.boneFillAlpha = alpha;
        return this;
    }

    /** Control points, {@code x y} each in picture pixels, drawn as squares; may be null (default). */
    public float[] controlPoints() {
        return controlPoints;
    }

    /** Sets the control points (referenced, not copied); null for none. */
    public RenderStyle controlPoints(float[] points) {
        if (points != null && points.length % 2 != 0) {
            throw new IllegalArgumentException("control points have " + points.length
                    + " floats, needs an even count (x y per point)");
        }
        this.controlPoints = points;
        return this;
    }

    /** Control point colour, {@code 0xAARRGGBB}; each square also gets a dark 1 px outline. */
    public int controlPointColor() {
        return controlPointColor;
    }

    public RenderStyle controlPointColor(int argb) {
        this.controlPointColor = argb;
        return this;
    }

    /**
     * Per-point colours, {@code 0xAARRGGBB} for point i at index i, overriding
     * {@link #controlPointColor()} (e.g. joints an auto-fit is unsure of in a warning colour); null
     * for one colour for all (default). Checked against the point count at draw time.
     */
    public int[] controlPointColors() {
        return controlPointColors;
    }

    /** Sets the per-point colours (referenced, not copied; refill between frames freely); null for none. */
    public RenderStyle controlPointColors(int[] argb) {
        this.controlPointColors = argb;
        return this;
    }

    /** Side of a control point square in output pixels (default 7). */
    public float controlPointSizePx() {
        return controlPointSizePx;
    }

    public RenderStyle controlPointSizePx(float size) {
        if (!(size > 0f) || Float.isInfinite(size)) {
            throw new IllegalArgumentException("control point size must be positive, got " + size);
        }
        this.controlPointSizePx = size;
        return this;
    }

    /**
     * Per-vertex overlay colours blended over the picture, {@code r g b a} per mesh vertex (0..1,
     * straight alpha), interpolated across triangles; null for none (default).
     */
    public float[] vertexColors() {
        return vertexColors;
    }

    /** Sets the per-vertex overlay (referenced, not copied); checked against the mesh at draw time. */
    public RenderStyle vertexColors(float[] rgba) {
        if (rgba != null && rgba.length % 4 != 0) {
            throw new IllegalArgumentException("vertex colours have " + rgba.length
                    + " floats, needs a multiple of 4 (r g b a per vertex)");
        }
        this.vertexColors = rgba;
        return this;
    }

    /** Whether a brush circle is drawn (see {@link #brushCircle}); none by default. */
    public boolean hasBrushCircle() {
        return brushRadius > 0f;
    }

    /** Centre x of the brush circle, picture pixels. */
    public float brushCircleX() {
        return brushX;
    }

    /** Centre y of the brush circle, picture pixels. */
    public float brushCircleY() {
        return brushY;
    }

    /** Radius of the brush circle in picture pixels (so it follows zoom), or 0 for none. */
    public float brushCircleRadius() {
        return brushRadius;
    }

    /** Colour of the brush circle, {@code 0xAARRGGBB}. */
    public int brushCircleColor() {
        return brushColor;
    }

    /**
     * A circle outline drawn over everything else (a brush's reach under the mouse): 1 px lines
     * in {@code argb}, with a dark 1 px line just outside so it shows on light and dark pictures.
     *
     * @param x      centre, picture pixels
     * @param y      centre, picture pixels
     * @param radius radius in picture pixels, positive
     */
    public RenderStyle brushCircle(float x, float y, float radius, int argb) {
        if (!(radius > 0f) || Float.isInfinite(radius) || !Float.isFinite(x) || !Float.isFinite(y)) {
            throw new IllegalArgumentException("brush circle needs a finite centre and a positive radius, got ("
                    + x + ", " + y + ") r " + radius);
        }
        brushX = x;
        brushY = y;
        brushRadius = radius;
        brushColor = argb;
        return this;
    }

    /** No brush circle. */
    public RenderStyle noBrushCircle() {
        brushRadius = 0f;
        return this;
    }

    /** Colour the target is cleared to, {@code 0xAARRGGBB} (default 0: transparent). */
    public int background() {
        return background;
    }

    public RenderStyle background(int argb) {
        this.background = argb;
        return this;
    }
}
