#version 330 core
// Per-vertex optics (water.vert) plus a faint moving ripple, so that the surface reads as
// water even where the swell is long and gentle; it fades with distance before it aliases.
uniform vec3 eyePosition_m;
uniform float time_s;
in vec3 worldPosition;
in vec3 waterRgb;
out vec4 fragColour;
void main() {
  vec2 xz = worldPosition.xz;
  // Three short wind waves from different directions, incommensurate so no plaid shows.
  float ripple = sin(dot(xz, vec2(0.62, 0.78)) * 1.13 + 1.9 * time_s) +
                 0.8 * sin(dot(xz, vec2(-0.85, 0.53)) * 1.71 - 2.3 * time_s) +
                 0.6 * sin(dot(xz, vec2(0.99, -0.14)) * 2.57 + 2.9 * time_s);
  float fade = exp(-length(eyePosition_m - worldPosition) / 70.0);
  fragColour = vec4(waterRgb * (1.0 + 0.02 * ripple * fade), 1.0);
}
