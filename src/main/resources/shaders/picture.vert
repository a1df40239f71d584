#version 150
// Textured canvas mesh. Attribute locations are bound by name from ShaderAttributes.

uniform mat4 uProjection;   // picture pixels -> clip space

in vec2 aPosition;          // deformed vertex, picture pixels, y down
in vec2 aUv;                // 0..1 over the picture, v = 0 at the top row

out vec2 vUv;

void main() {
    vUv = aUv;
    gl_Position = uProjection * vec4(aPosition, 0.0, 1.0);
}
