#version 150
// Flat or per-vertex coloured geometry: wireframe, bones, control points, weight overlays.

uniform mat4 uProjection;   // picture pixels -> clip space

in vec2 aPosition;          // picture pixels, y down
in vec4 aColor;             // straight (non-premultiplied) RGBA, 0..1

out vec4 vColor;            // premultiplied

void main() {
    vColor = vec4(aColor.rgb * aColor.a, aColor.a);
    gl_Position = uProjection * vec4(aPosition, 0.0, 1.0);
}
