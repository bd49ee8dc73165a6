#version 330 core
// The sea surface: a water mesh (water_mesh.hpp, water_rings.hpp) lifted to the drawn
// surface's elevation, and what varies slowly over it, evaluated here rather than per
// fragment (llvmpipe pays for every fragment). Distant water hands its detail on without
// aliasing: a vertex takes the relief its cells can carry (the patch's mip level of the
// cell's size: the mean elevation over the cell, and none where a crest would stand less
// than a few pixels tall: reliefWeight), the swell's slopes at the level a pixel's footprint
// calls for (far out they average into roughness, as LEAN mapping does), and beyond the
// patch only the sea's statistics remain. Also here: where the view ray meets the seabed
// (beneath a flat sea the ray to the seabed is a fixed multiple of the ray to the surface,
// so its end interpolates linearly over the mesh), the water's attenuation and veil along
// that ray, the seabed's light, and the whitecaps' cover.
#include "common.glsl"
layout(location = 0) in vec3 vertex;  // x, z relative to meshOrigin; the size of its cells
uniform mat4 clipFromWorld;
uniform vec2 meshOrigin;       // world (x, z) of the mesh's origin: the eye's ground point, or 0
uniform vec2 pixelFootprint;   // metres a pixel spans facing the eye: x * distance + y
uniform float farMeanSquare;   // the patch's mean squared slope (its top mip level)
out vec3 worldPosition;
out vec2 swellSlope;       // resolved, true (not yet slopeGain) slopes
out float swellVariance;   // of the slopes too small to resolve here
out float footprint;       // a pixel's size on the water here, metres
out float whitecap;        // the whitecaps' cover at the pixel's scale
out vec2 seabedXz;         // where the view ray meets the seabed
out vec3 seabedLit;        // seabedLight there, hill-shaded and attenuated along the ray
out vec3 veil;             // the water's own glow along the ray, hill-shaded
out float eyeUnderSea;     // 1: the eye is below the drawn sea above it (the same at every vertex)
void main() {
  vec2 xz = meshOrigin + vertex.xy;
  vec2 uv = patchUv(xz);
  float weight = patchFade(uv);
  float texel_m = 1.0 / (surfaceUvScale.x * float(textureSize(surfacePatch, 0).x));
  float reliefLevel = log2(max(vertex.z / texel_m, 1.0));
  vec3 p = vec3(xz.x, reliefWeight(xz) * textureLod(surfacePatch, uv, reliefLevel).x * weight, xz.y);
  vec3 ray = viewRay(p);
  footprint = (pixelFootprint.x * length(p - eyePosition_m) + pixelFootprint.y) / max(-ray.y, 0.002);
  float level = log2(max(footprint / texel_m, 1.0));
  vec4 swell = textureLod(surfacePatch, uv, level);
  swellSlope = swell.yz * weight;
  swellVariance = max(mix(farMeanSquare, swell.w, weight) - dot(swellSlope, swellSlope), 0.0) + unresolvedVariance;
  whitecap = textureLod(foamCover, uv, level).r * weight;
  float toBed = (p.y + depth_m) / max(-ray.y, 1e-3);
  seabedXz = p.xz + toBed * ray.xz;
  vec3 transmitted = exp(-toBed * kWaterExtinction);
  float shading = hillShading(surfaceNormal(vec3(0.0, swellSlope)));
  seabedLit = seabedLight(seabedXz) * transmitted * shading;
  veil = kWaterBody * (1.0 - transmitted) * shading;
  eyeUnderSea = orthographic == 0 && eyePosition_m.y < meshY(eyePosition_m.xz) ? 1.0 : 0.0;
  worldPosition = p;
  gl_Position = clipFromWorld * vec4(p, 1.0);
}
