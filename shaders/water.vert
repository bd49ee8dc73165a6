#version 330 core
// The sea surface: the static grid (water_mesh.hpp) lifted to the sampled elevation, and
// what varies slowly over it, evaluated here rather than per fragment (llvmpipe pays for
// every fragment): the swell's slopes, at the mip level a pixel's footprint calls for (far
// out they average into roughness, as LEAN mapping does, instead of aliasing); where the
// view ray meets the seabed (the flat sea's ray to the seabed is a fixed multiple of its
// ray to the surface, so its end interpolates linearly over the grid); the water's
// attenuation and veil along that ray, and the seabed's light.
#include "common.glsl"
layout(location = 0) in vec3 position_m;
uniform mat4 clipFromWorld;
uniform vec2 pixelFootprint;  // metres a pixel spans facing the eye: x * distance + y
out vec3 worldPosition;
out vec2 swellSlope;       // resolved, true (not yet kSlopeGain) slopes
out float swellVariance;   // of the slopes too small to resolve here
out vec2 seabedXz;         // where the view ray meets the seabed
out vec3 seabedLit;        // seabedLight there, hill-shaded and attenuated along the ray
out vec3 veil;             // the water's own glow along the ray, hill-shaded
void main() {
  vec2 uv = patchUv(position_m.xz);
  float weight = patchFade(uv);
  vec3 p = vec3(position_m.x, textureLod(surfacePatch, uv, 0.0).x * weight, position_m.z);
  vec3 ray = viewRay(p);
  float footprint_m = (pixelFootprint.x * length(p - eyePosition_m) + pixelFootprint.y) / max(-ray.y, 0.02);
  float texel_m = 1.0 / (surfaceUvScale.x * float(textureSize(surfacePatch, 0).x));
  vec4 swell = textureLod(surfacePatch, uv, log2(max(footprint_m / texel_m, 1.0)));
  float farMeanSquare = textureLod(surfacePatch, vec2(0.5), 16.0).w;  // the patch's own
  swellSlope = swell.yz * weight;
  swellVariance = max(mix(farMeanSquare, swell.w, weight) - dot(swellSlope, swellSlope), 0.0);
  float toBed = (p.y + depth_m) / max(-ray.y, 1e-3);
  seabedXz = p.xz + toBed * ray.xz;
  vec3 transmitted = exp(-toBed * kWaterExtinction);
  float shading = hillShading(surfaceNormal(vec3(0.0, swellSlope)));
  seabedLit = seabedLight(seabedXz) * transmitted * shading;
  veil = kWaterBody * (1.0 - transmitted) * shading;
  worldPosition = p;
  gl_Position = clipFromWorld * vec4(p, 1.0);
}
