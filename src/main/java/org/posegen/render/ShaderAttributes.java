package org.posegen.render;

/**
 * Vertex attribute locations and the GLSL names they are bound to before linking
 * ({@code glBindAttribLocation}), shared by every shader in {@code shaders/}. GLSL 150 has no
 * {@code layout(location = ...)}, so this class is the one place the numbers live.
 */
final class ShaderAttributes {
    /** vec2 position in picture pixels. */
    static final int POSITION = 0;
    static final String POSITION_NAME = "aPosition";
    /** vec2 texture coordinate, v = 0 at the picture's top row. */
    static final int UV = 1;
    static final String UV_NAME = "aUv";
    /** vec4 straight-alpha colour; the vertex shader premultiplies it. */
    static final int COLOR = 2;
    static final String COLOR_NAME = "aColor";
    /** The fragment shader output bound to draw buffer 0. */
    static final String FRAG_COLOR_NAME = "fragColor";

    private ShaderAttributes() {
    }
}
