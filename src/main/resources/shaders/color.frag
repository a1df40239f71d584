#version 150

in vec4 vColor;             // premultiplied

out vec4 fragColor;

void main() {
    fragColor = vColor;
}
