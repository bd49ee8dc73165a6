#version 330 core
// Solid objects: their light comes from object.vert; decided here, per fragment, by
// sampling the sea's mesh along the ray to the eye (perspective views): whether a crest
// between the eye and the fragment hides it (then the sea drawn behind shows: the fragment
// is discarded), how much water a submerged fragment is seen through (its own water column
// and any crest the ray passes inside), and the foam where the ray leaves the water. The
// orthographic views, and frames in which no crest can hide anything (the variant without
// CREST_MARCH), take the light through the water column that object.vert interpolates.
// Either way the waterline is where the interpolated depth below the surface changes sign.
#include "common.glsl"
#include "foam.glsl"
in vec3 worldPosition;
in vec3 lit;
in float depthBelow_m;
in float underwaterPath_m;
in vec3 waterTint;
in vec3 waterAdded;
in vec3 surfacePass;
in vec3 surfaceGlint;
uniform float marchStep_m;     // between the samples of the sea along the ray to the eye
uniform vec2 pixelFootprint;   // metres a pixel spans facing the eye: x * distance + y
out vec4 fragColour;

#ifdef CREST_MARCH
const int kMarchSteps = 20;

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
  bool climbsClear = d.y > steepestSlope * length(d.xz);
  if (reach_m <= start_m || climbsClear) return max(flatPath_m, 0.0);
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
  vec3 p = worldPosition;
#ifdef CREST_MARCH
  if (sideView == 0 && orthographic == 0 && eyePosition_m.y > surfaceY(eyePosition_m.xz)) {
    float path_m = waterLeftAt(p, depthBelow_m / max(-viewRay(p).y, 1e-3));
    if (path_m < 0.0) discard;
    vec3 colour = lit;
    if (path_m > 0.0) {
      vec3 transmitted = exp(-path_m * kWaterExtinction);
      colour = (lit * transmitted + kWaterBody * (1.0 - transmitted)) * surfacePass + surfaceGlint;
      // The foam on the surface where the ray leaves the water.
      vec3 crossing = p + path_m * normalize(eyePosition_m - p);
      vec2 uv = patchUv(crossing.xz);
      float whitecap = textureLod(foamCover, uv, 0.0).r * patchFade(uv);
      float footprint_m = pixelFootprint.x * length(crossing - eyePosition_m) + pixelFootprint.y;
      float foam = foamShown(crossing.xz, foamCoverAt(crossing.xz, whitecap), footprint_m);
      colour = mix(colour, foamLight(vec3(0.0, 1.0, 0.0)), foam);
    }
    fragColour = vec4(colour, 1.0);
    return;
  }
#endif
  // No crest can hide the object (or an orthographic view): object.vert's light through
  // the water column above it.
  fragColour = vec4(depthBelow_m > 0.0 ? lit * waterTint + waterAdded : lit, 1.0);
}
