#version 330 core
// The sea surface seen from above (or below). The optics vary smoothly over the grid, so
// they are evaluated per vertex (the fragment work is what llvmpipe pays for, several
// times over with MSAA): sky reflection by Fresnel's law, a sheen towards the sun, and what
// lies beneath along the view ray, open water fading into the sunlit seabed. Submerged
// objects are drawn afterwards and apply the same optics themselves (throughWater).
#include "common.glsl"
layout(location = 0) in vec3 position_m;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 clipFromWorld;
out vec3 worldPosition;
out vec3 waterRgb;

vec3 seenFromAbove(vec3 p, vec3 n, vec3 toEye) {
  float f = fresnel(dot(n, toEye));
  vec3 reflected = reflect(-toEye, n);
  vec3 down = -toEye;
  vec3 beneath = kWaterFog;
  if (down.y < 0.0) {
    float toBed = (p.y + depth_m) / -down.y;
    vec3 bedLit = kSand * underwaterLight(depth_m) * (0.45 + 0.65 * max(sunDirection.y, 0.0));
    beneath = mix(kWaterFog, bedLit, exp(-toBed / visibility_m));
  }
  float sheen = pow(max(dot(reflected, sunDirection), 0.0), 40.0);
  return mix(beneath, skyColour(reflected), f) + 0.25 * sheen * kSunColour;
}

void main() {
  worldPosition = position_m;
  vec3 n = normalize(normal);
  vec3 toEye = normalize(eyePosition_m - position_m);
  if (eyePosition_m.y < position_m.y) {
    waterRgb = mix(kWaterFog * 1.6, kWaterFog, exp(-length(eyePosition_m - position_m) / visibility_m));
  } else {
    waterRgb = seenFromAbove(position_m, n, toEye);
  }
  gl_Position = clipFromWorld * vec4(position_m, 1.0);
}
