#version 330 core
// Bilinear and nothing else, so that llvmpipe takes its fast path for plain texture copies.
in vec2 uv;
uniform sampler2D background;
out vec4 fragColour;
void main() { fragColour = texture(background, uv); }
