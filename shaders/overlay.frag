#version 330 core
// Glyph coverage from the font atlas; a negative u marks a solid (untextured) quad.
in vec2 uv;
in vec4 tint;
uniform sampler2D fontAtlas;
out vec4 fragColour;
void main() {
  float coverage = uv.x < 0.0 ? 1.0 : texture(fontAtlas, uv).r;
  fragColour = vec4(tint.rgb, tint.a * coverage);
}
