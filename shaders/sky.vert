#version 330 core
// The sky behind everything: a screen-space grid over the part above the horizon. Its
// colour varies slowly, so it is evaluated per vertex: a full-screen per-pixel pass costs
// llvmpipe ~10 ms a frame (PLATFORM.md).
#include "common.glsl"
layout(location = 0) in vec2 ndcPosition;
layout(location = 1) in vec3 viewDirection;
out vec3 skyRgb;
void main() {
  skyRgb = skyColour(normalize(viewDirection));
  gl_Position = vec4(ndcPosition, 0.0, 1.0);
}
