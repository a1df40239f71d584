#version 150
// The texture holds premultiplied alpha, so linear filtering never mixes in the colour of
// transparent texels; blending is glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).

uniform sampler2D uPicture;
uniform float uOpacity;     // 0..1, scales the whole premultiplied colour
uniform vec4 uTint;         // rgb a colour, a how much of it replaces the picture's (0: none)

in vec2 vUv;

out vec4 fragColor;

void main() {
    vec4 c = texture(uPicture, vUv);
    c.rgb = mix(c.rgb, uTint.rgb * c.a, uTint.a); // premultiplied: the tint scaled by the texel's alpha
    fragColor = c * uOpacity;
}
