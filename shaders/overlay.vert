#version 330 core
// Text, panels and the colour bar in pixels, y down from the top-left corner.
layout(location = 0) in vec2 position_px;
layout(location = 1) in vec2 atlasUv;
layout(location = 2) in vec4 colour;
uniform vec2 viewport_px;
out vec2 uv;
out vec4 tint;
void main() {
  uv = atlasUv;
  tint = colour;
  gl_Position = vec4(2.0 * position_px.x / viewport_px.x - 1.0, 1.0 - 2.0 * position_px.y / viewport_px.y, 0.0, 1.0);
}
