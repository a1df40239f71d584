#version 150
#ifdef GL_ARB_gpu_shader5
#extension GL_ARB_gpu_shader5 : enable
#define PRECISE precise
#else
#define PRECISE
#endif
// The texture holds premultiplied alpha, so linear filtering never mixes in the colour of
// transparent texels; blending is glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).

uniform sampler2D uPicture;
uniform float uOpacity;     // 0..1, scales the whole premultiplied colour
uniform vec4 uTint;         // rgb a colour, a how much of it replaces the picture's (0: none)
uniform vec4 uTexBox;       // a texture of part of the picture: its first texel's picture x y, its size in
                            // texels (powers of two, so the move below is exact); z = 0: the whole picture
uniform vec2 uPictureSize;  // the picture's width and height in pixels (read when uTexBox.z > 0)

in vec2 vUv;

out vec4 fragColor;

void main() {
    PRECISE vec2 t = vUv * uPictureSize; // rounded as the sampler rounds the whole picture's coordinates (no fused multiply-add)
    PRECISE vec2 uv = (t - uTexBox.xy) / uTexBox.zw;
    vec4 c = texture(uPicture, uTexBox.z > 0.0 ? uv : vUv);
    c.rgb = mix(c.rgb, uTint.rgb * c.a, uTint.a); // premultiplied: the tint scaled by the texel's alpha
    fragColor = c * uOpacity;
}
