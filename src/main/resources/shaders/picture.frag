#version 150
// The texture holds premultiplied alpha, so linear filtering never mixes in the colour of
// transparent texels; blending is glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).

uniform sampler2D uPicture;
uniform float uOpacity;     // 0..1, scales the whole premultiplied colour

in vec2 vUv;

out vec4 fragColor;

void main() {
    fragColor = texture(uPicture, vUv) * uOpacity;
}
