#version 330 core
// Solid objects (buoy, rope, clump, anchor) in world coordinates (metres), lit and seen
// through the water per vertex: their triangles are small on the screen, and llvmpipe pays
// for every fragment, many times over with MSAA. Lit by sun and sky (in the sunlight left
// at the vertex's depth); under water, what reaches the eye is the light attenuated along
// the ray's path under the surface and veiled by the water's glow, then passed through the
// surface where the ray crosses it, under its reflection of the sky, as the open water
// around them is drawn (water.frag). The depth below the surface is signed (negative above
// the water) and linear along the hull's vertical edges, so its interpolated sign marks the
// waterline across a triangle (the path along a perspective ray, depth over the ray's
// steepness, is not: near the eye's height the ray's steepness goes to 0).
#include "common.glsl"
layout(location = 0) in vec3 position_m;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 clipFromWorld;
uniform float emission;   // 0 = lit, 1 = glows in its own colour (the buoy's light)
uniform float shininess;  // Phong exponent; 0 = matte
out vec3 worldPosition;
out vec3 lit;             // in the air
out float depthBelow_m;     // under the surface, > 0 under water
out float underwaterPath_m;
out vec3 waterTint;       // under water: lit * waterTint + waterAdded
out vec3 waterAdded;
out vec3 surfacePass;     // what the surface lets through (1 - Fresnel), hill-shaded: object.frag
out vec3 surfaceGlint;    // and what it reflects, for a path under water found per fragment
void main() {
  vec3 p = position_m;
  float depthBelow = surfaceY(p.xz) - p.y;
  depthBelow_m = depthBelow;
  vec3 sunlit = sideView == 1 ? vec3(1.0) : sunlightAt(depthBelow);
  lit = mix(sunlit * shade(colour.rgb, p, normalize(normal), shininess), colour.rgb, emission);
  vec3 ray = viewRay(p);
  bool eyeUnder = orthographic == 0 && eyePosition_m.y < surfaceY(eyePosition_m.xz);
  vec4 surface = vec4(0.0);  // surfaceOptics where the ray crosses the surface
  float shading = 1.0;
  surfacePass = vec3(1.0);
  surfaceGlint = vec3(0.0);
  if (sideView == 1) {
    // The side view is a diagram: its colours stay true at depth (only a light tint).
    underwaterPath_m = depthBelow;
    float tint = depthBelow > 0.0 ? 0.12 : 0.0;
    waterTint = vec3(1.0 - tint);
    waterAdded = tint * sectionColour(max(depthBelow, 0.0));
  } else {
    if (eyeUnder) {
      // The part of the ray below the surface (taken as level between the eye and p); the
      // surface seen from below is not drawn.
      float rayLength = length(p - eyePosition_m);
      float eyeDepth = surfaceY(eyePosition_m.xz) - eyePosition_m.y;
      underwaterPath_m = depthBelow > 0.0 ? rayLength : rayLength * eyeDepth / max(abs(p.y - eyePosition_m.y), 1e-3);
    } else {
      underwaterPath_m = depthBelow / max(-ray.y, 1e-3);
      vec3 crossing = p - max(underwaterPath_m, 0.0) * ray;
      vec3 n = surfaceNormal(surfaceExact(crossing.xz));
      surface = surfaceOptics(ray, n, rippleSlope);
      shading = hillShading(n);
    }
    vec3 transmitted = exp(-max(underwaterPath_m, 0.0) * kWaterExtinction);
    surfacePass = vec3(shading * (1.0 - surface.a));
    surfaceGlint = surface.rgb;
    waterTint = transmitted * surfacePass;
    waterAdded = kWaterBody * (1.0 - transmitted) * surfacePass + surfaceGlint;
  }
  worldPosition = p;
  gl_Position = clipFromWorld * vec4(p, 1.0);
}
