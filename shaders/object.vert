#version 330 core
// Solid objects (buoy, rope, clump, anchor) in world coordinates (metres), lit and seen
// through the water per vertex: their triangles are small on the screen, and llvmpipe pays
// for every fragment, many times over with MSAA. Lit by sun and sky (in the sunlight left
// at the vertex's depth); under water, what reaches the eye is the light attenuated along
// the ray's path under the surface and veiled by the water's glow, then passed through the
// surface where the ray leaves the water, under its reflection of the sky, as the open
// water around them is drawn (water.frag). The depth below the surface is signed (negative
// above the water) and linear along the hull's vertical edges, so its interpolated sign
// marks the waterline across a triangle (the path along a perspective ray, depth over the
// ray's steepness, is not: near the eye's height the ray's steepness goes to 0).
//
// With CREST_MARCH (a frame in which a crest may stand between the eye and the system:
// frame_renderer.cpp), the ray from the vertex to the eye samples the sea's mesh on its
// way: a vertex behind a crest is hidden (object.frag discards the part of a triangle
// nearer its hidden vertices: the hull is cut into rows for it), and a submerged one is
// seen through the water the ray passes, to where it leaves the water, with the foam there.
// Per vertex, not per fragment: the system has some thousand vertices and llvmpipe
// would pay for the samples at every one of tens of thousands of fragments.
#include "common.glsl"
#include "foam.glsl"
layout(location = 0) in vec3 position_m;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 clipFromWorld;
uniform float emission;   // 0 = lit, 1 = glows in its own colour (the buoy's light)
uniform float shininess;  // Phong exponent; 0 = matte
uniform float marchStep_m;     // between the samples of the sea along the ray to the eye
out vec3 worldPosition;
out vec3 lit;             // in the air
out float depthBelow_m;   // under the surface, > 0 under water
out float hidden;         // 1: a crest stands between the vertex and the eye
out vec3 waterTint;       // under water: lit * waterTint + waterAdded
out vec3 waterAdded;

#ifdef CREST_MARCH
const int kMarchSteps = 48;
const float kThroughCrest = 2.0, kThroughCrest_m = 1.0;

// Along the ray from p towards the eye, between the lowest trough and the highest crest
// (below, all is water; above, none): the distance at which it last leaves the water (0 for
// p in the air), or -1 when, having left it, it enters water again (a crest hides p). A ray
// that rises more steeply than the sea's steepest slope, once out of the water, stays out:
// its path is the water column above p (flatPath_m).
float waterLeftAt(vec3 p, float flatPath_m) {
  vec3 toEye = eyePosition_m - p;
  float length_m = length(toEye);
  vec3 d = toEye / length_m;
  float depth = meshY(p.xz) - p.y;  // > 0 under the water
  float reach_m = d.y > 1e-4 ? min(length_m, (crestTop_m - p.y) / d.y) : length_m;
  float start_m = d.y > 1e-4 && depth > 0.0 ? clamp((troughBottom_m - p.y) / d.y, 0.0, reach_m) : 0.0;
  if (reach_m <= start_m || d.y > steepestSlope * length(d.xz)) return max(flatPath_m, 0.0);
  int steps = clamp(int(ceil((reach_m - start_m) / marchStep_m)), 2, kMarchSteps);
  float step_m = (reach_m - start_m) / float(steps);
  float left_m = depth > 0.0 ? -1.0 : 0.0;
  if (start_m > 0.0) depth = meshY((p + d * start_m).xz) - (p.y + d.y * start_m);
  for (int i = 1; i <= steps; ++i) {
    float s = start_m + step_m * float(i);
    vec3 q = p + d * s;
    float next = meshY(q.xz) - q.y;
    if (left_m < 0.0) {
      // Still in the water: where it crosses the surface between the two samples.
      if (next <= 0.0) left_m = s - step_m * next / (next - depth);
    } else if (next > 0.0) {
      return -1.0;
    }
    depth = next;
  }
  return max(left_m, 0.0);
}
#endif

void main() {
  vec3 p = position_m;
  float depthBelow = surfaceY(p.xz) - p.y;
  depthBelow_m = depthBelow;
  hidden = 0.0;
  vec3 sunlit = sideView == 1 ? vec3(1.0) : sunlightAt(depthBelow);
  lit = mix(sunlit * shade(colour.rgb, p, normalize(normal), shininess), colour.rgb, emission);
  vec3 ray = viewRay(p);
  bool eyeUnder = orthographic == 0 && eyePosition_m.y < surfaceY(eyePosition_m.xz);
  if (sideView == 1) {
    // The side view is a diagram: its colours stay true at depth (only a light tint).
    float tint = depthBelow > 0.0 ? 0.12 : 0.0;
    waterTint = vec3(1.0 - tint);
    waterAdded = tint * sectionColour(max(depthBelow, 0.0));
  } else {
    vec4 surface = vec4(0.0);  // surfaceOptics where the ray leaves the water
    float shading = 1.0;
    float path_m;
    vec3 crossing;
    if (eyeUnder) {
      // The part of the ray below the surface (taken as level between the eye and p); the
      // surface seen from below is not drawn.
      float rayLength = length(p - eyePosition_m);
      float eyeDepth = surfaceY(eyePosition_m.xz) - eyePosition_m.y;
      path_m = depthBelow > 0.0 ? rayLength : rayLength * eyeDepth / max(abs(p.y - eyePosition_m.y), 1e-3);
      crossing = p;
    } else {
      path_m = max(depthBelow / max(-ray.y, 1e-3), 0.0);
#ifdef CREST_MARCH
      // Hidden too: a submerged vertex whose ray is mostly in a crest's water, not its own
      // (it leaves the water more than twice as far as through the water column above the
      // vertex, and a metre more): the crest's face is what shows, as over the dry hull
      // behind the same crest. Deeper down (a spar's tail seen from a low eye), the ray's
      // path is mostly the water above the vertex, however the waves in front lengthen it:
      // clear water (kWaterExtinction) shows it through them, dimmed and blued.
      float marched_m = orthographic == 0 ? waterLeftAt(p, path_m) : path_m;
      hidden = marched_m < 0.0 || marched_m > kThroughCrest * path_m + kThroughCrest_m ? 1.0 : 0.0;
      path_m = max(marched_m, 0.0);
#endif
      crossing = p - path_m * ray;
      vec3 n = surfaceNormal(surfaceExact(crossing.xz));
      surface = surfaceOptics(ray, n, rippleSlope);
      shading = hillShading(n);
    }
    vec3 transmitted = exp(-path_m * kWaterExtinction);
    vec3 surfacePass = vec3(shading * (1.0 - surface.a));
    waterTint = transmitted * surfacePass;
    waterAdded = kWaterBody * (1.0 - transmitted) * surfacePass + surface.rgb;
#ifdef CREST_MARCH
    // The foam on the surface where the ray leaves the water (the whitecaps' and the
    // hull's ring), over what is seen through it.
    if (!eyeUnder && depthBelow > 0.0) {
      vec2 uv = patchUv(crossing.xz);
      float whitecap = textureLod(foamCover, uv, 0.0).r * patchFade(uv);
      float foam = foamShownSmooth(foamCoverAt(crossing.xz, whitecap));
      waterTint *= 1.0 - foam;
      waterAdded = mix(waterAdded, foamLight(vec3(0.0, 1.0, 0.0)), foam);
    }
#endif
  }
  worldPosition = p;
  gl_Position = clipFromWorld * vec4(p, 1.0);
}
