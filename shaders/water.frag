#version 330 core
// The sea surface, per fragment: the normal from the swell's (water.vert) and the wind
// ripples' slopes, the sky's reflection by Fresnel's law and the sun's glint, over what
// lies beneath along the view ray (the seabed fading into the water's own colour), and the
// foam on it. Submerged objects are drawn afterwards and apply the same optics themselves
// (object.vert, object.frag).
#include "common.glsl"
#include "foam.glsl"
in vec3 worldPosition;
in vec2 swellSlope;
in float swellVariance;
in float footprint;
in float whitecap;
in vec2 seabedXz;
in vec3 seabedLit;
in vec3 veil;
in float eyeUnderSea;
out vec4 fragColour;
void main() {
  vec3 p = worldPosition;
  // The wind's ripples (wind_ripples.hpp): mipmapped, their slopes average out with
  // distance and their variance remains, as roughness (LEAN mapping).
  vec4 ripples = rippleRange * texture(ripplePattern, p.xz / rippleTile_m);
  vec2 windSlope = 2.0 * ripples.xy - rippleRange;
  vec2 slope = slopeGain * swellSlope + windSlope;
  // Only resolved swell is exaggerated (slopeGain); as roughness it counts as it is, so
  // the sea does not darken where the patch's waves give way to its statistics.
  float variance = swellVariance + max(rippleRange * ripples.w - dot(windSlope, windSlope), 0.0);
  vec3 n = normalize(vec3(-slope.x, 1.0, -slope.y));
  vec3 ray = viewRay(p);
  if (eyeUnderSea > 0.5) {
    // The eye under the sea: the bright underside of the surface through the water. (A crest
    // standing higher than an eye in the air is its face towards the eye, lit as any water.)
    fragColour = vec4(waterPath(1.8 * kWaterBody + 0.3 * kSkyHorizon, length(p - eyePosition_m)), 1.0);
    return;
  }
  vec3 beneath = seabedColour(seabedXz, seabedLit) + veil;
  vec4 surface = surfaceOptics(ray, n, sqrt(variance));
  vec3 water = beneath * (1.0 - surface.a) + surface.rgb;
  float foam = foamShown(p.xz, foamCoverAt(p.xz, whitecap), footprint);
  fragColour = vec4(mix(water, foamLight(n), foam), 1.0);
}
