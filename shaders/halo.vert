#version 330 core
// A lantern's glow (render/lantern_halo.hpp): a square facing the camera, in world coordinates
// (metres).
layout(location = 0) in vec3 position_m;
layout(location = 2) in vec4 colour;
uniform mat4 clipFromWorld;
out vec3 worldPosition;
out vec4 glowColour;
void main() {
  worldPosition = position_m;
  glowColour = colour;
  gl_Position = clipFromWorld * vec4(position_m, 1.0);
}
