package org.posegen.render;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;

/**
 * One picture as a GL texture: premultiplied RGBA8, trilinear filtering (linear within and between
 * mipmap levels), clamped edges, texture row 0 = the picture's top row (v = 0). Premultiplying
 * before upload means filtering never blends in the colour of transparent pixels, so anti-aliased
 * edges show no dark fringe; the picture shader and the blending ({@code GL_ONE,
 * GL_ONE_MINUS_SRC_ALPHA}) expect premultiplied texels.
 *
 * <p>Threads: create, upload, bind and dispose with the same context current on the calling
 * thread. {@link #upload} allocates a buffer of the picture's size (call it when the picture
 * changes, not per frame); {@link #bind} does not allocate.
 */
final class PictureTexture {
    private final int[] scratch = new int[1];
    private int texture;
    private int maxSize;
    private boolean hasPicture;
    private int uploads;
    private final float[] place = new float[6];

    /** Creates the texture name in the current context. */
    PictureTexture(GL3 gl) {
        gl.glGenTextures(1, scratch, 0);
        texture = scratch[0];
        gl.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE, scratch, 0);
        maxSize = scratch[0];
        GlSupport.checkError(gl, "PictureTexture: create");
    }

    /** Largest picture side {@link #upload} accepts ({@code GL_MAX_TEXTURE_SIZE}). */
    int maxSize() {
        return maxSize;
    }

    /** True once a picture was uploaded and not cleared with {@code upload(gl, null)}. */
    boolean hasPicture() {
        return hasPicture;
    }

    /** How many pictures {@link #upload} has uploaded since construction (for tests of upload caches). */
    int uploadCount() {
        return uploads;
    }

    /**
     * Uploads a picture, premultiplied; leaves no texture bound on unit 0.
     *
     * @param picture any {@link BufferedImage} type, or null to mark the texture empty (nothing is drawn with it)
     * @throws IllegalArgumentException if a side exceeds {@link #maxSize()}
     */
    void upload(GL3 gl, BufferedImage picture) {
        if (picture == null) {
            hasPicture = false;
            return;
        }
        int w = picture.getWidth();
        int h = picture.getHeight();
        checkSize(w, h);
        upload(gl, picture, w, h);
        java.util.Arrays.fill(place, 0f);
    }

    /**
     * Uploads a picture of part of a larger one (a body part's texture cropped to its box): its
     * pixel (0, 0) lies at picture pixel ({@code x}, {@code y}) of a {@code pictureWidth x
     * pictureHeight} picture, the one the meshes drawn with it have their uvs over. The texture is
     * padded to powers of two by repeating the last column and row (as the edge clamp of the whole
     * picture would read them), so the shader's move from picture to texture coordinates is exact
     * and a picture drawn from its parts' textures shows the same pixels as from whole-picture ones.
     */
    void upload(GL3 gl, BufferedImage picture, int x, int y, int pictureWidth, int pictureHeight) {
        int w = picture.getWidth(), h = picture.getHeight();
        checkSize(w, h);
        int pw = padded(w), ph = padded(h);
        upload(gl, picture, pw, ph);
        place[0] = x;
        place[1] = y;
        place[2] = pw;
        place[3] = ph;
        place[4] = pictureWidth;
        place[5] = pictureHeight;
    }

    /** The next power of two from {@code side}, or the side itself when that would pass {@link #maxSize()}. */
    private int padded(int side) {
        int p = Integer.highestOneBit(Math.max(1, side - 1)) << 1;
        p = side <= 1 ? 1 : p;
        return p <= maxSize ? p : side;
    }

    /**
     * Where the texture lies on the picture its meshes' uvs cover: x, y of its first texel in
     * picture pixels, its width and height in texels (0 when it is the whole picture), the picture's
     * width and height. The live array, for the picture shader's uniforms.
     */
    float[] place() {
        return place;
    }

    private void checkSize(int w, int h) {
        if (w > maxSize || h > maxSize) {
            throw new IllegalArgumentException("picture is " + w + "x" + h
                    + " pixels, larger than this OpenGL's maximum texture size " + maxSize);
        }
    }

    /** Uploads the picture into a {@code tw x th} texture (at least its size), the last column and row repeated beyond it. */
    private void upload(GL3 gl, BufferedImage picture, int tw, int th) {
        int w = picture.getWidth();
        int h = picture.getHeight();
        ByteBuffer pixels = Buffers.newDirectByteBuffer(tw * th * 4);
        int[] row = new int[w];
        for (int y = 0; y < th; y++) { // top row first: texture row 0 is v = 0, the picture's top
            picture.getRGB(0, Math.min(y, h - 1), w, 1, row, 0, w);
            for (int x = 0; x < tw; x++) {
                int argb = row[Math.min(x, w - 1)];
                int a = argb >>> 24;
                pixels.put((byte) premultiply((argb >> 16) & 0xFF, a));
                pixels.put((byte) premultiply((argb >> 8) & 0xFF, a));
                pixels.put((byte) premultiply(argb & 0xFF, a));
                pixels.put((byte) a);
            }
        }
        pixels.flip();

        gl.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT, scratch, 0);
        int oldAlignment = scratch[0];
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        gl.glActiveTexture(GL.GL_TEXTURE0);
        gl.glBindTexture(GL.GL_TEXTURE_2D, texture);
        gl.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, tw, th, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, pixels);
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, oldAlignment);
        gl.glGenerateMipmap(GL.GL_TEXTURE_2D);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
        gl.glBindTexture(GL.GL_TEXTURE_2D, 0);
        GlSupport.checkError(gl, "PictureTexture.upload " + tw + "x" + th);
        hasPicture = true;
        uploads++;
    }

    /** Binds the texture to unit 0. */
    void bind(GL3 gl) {
        gl.glActiveTexture(GL.GL_TEXTURE0);
        gl.glBindTexture(GL.GL_TEXTURE_2D, texture);
    }

    /** Deletes the texture name; safe to call twice. */
    void dispose(GL3 gl) {
        if (texture != 0) {
            scratch[0] = texture;
            gl.glDeleteTextures(1, scratch, 0);
            texture = 0;
        }
        hasPicture = false;
    }

    /** One 8-bit channel times alpha / 255, rounded to nearest. */
    static int premultiply(int channel, int alpha) {
        return (channel * alpha + 127) / 255;
    }
}
