#version 330 core
// The sea surface, per fragment: the normal from the swell's (water.vert) and the wind
// ripples' slopes, the sky's reflection by Fresnel's law and the sun's glint, over what
// lies beneath along the view ray (the seabed fading into the water's own colour).
// Submerged objects are drawn afterwards and apply the same optics themselves (seenFromEye).
#include "common.glsl"
in vec3 worldPosition;
in vec2 swellSlope;
in float swellVariance;
in vec2 seabedXz;
in vec3 seabedLit;
in vec3 veil;
out vec4 fragColour;
void main() {
  vec3 p = worldPosition;
  // The wind's ripples: two layers of their tile drifting apart, so that no pattern stands
  // still; the second turned (its slopes turned back) and smaller. Mipmapped, their slopes
  // average out with distance and their variance remains, as roughness (LEAN mapping).
  const mat2 kTurn = mat2(0.8, 0.6, -0.6, 0.8);
  vec2 tile = p.xz / kRippleTile_m;
  vec4 ripples = texture(ripplePattern, tile + time_s * vec2(0.16, 0.05));
  vec4 cross = texture(ripplePattern, kTurn * tile * 1.37 + time_s * vec2(0.11, -0.09));
  vec2 slope = kSlopeGain * swellSlope + ripples.xy + transpose(kTurn) * cross.xy;
  // Only resolved swell is exaggerated (kSlopeGain); as roughness it counts as it is, so
  // the sea does not darken where the patch's waves give way to its statistics.
  float variance = swellVariance + max(ripples.w - dot(ripples.xy, ripples.xy), 0.0) +
                   max(cross.w - dot(cross.xy, cross.xy), 0.0);
  vec3 n = normalize(vec3(-slope.x, 1.0, -slope.y));
  vec3 ray = viewRay(p);
  if (orthographic == 0 && eyePosition_m.y < p.y) {
    // Seen from below: the bright underside of the surface through the water.
    fragColour = vec4(waterPath(1.8 * kWaterBody + 0.3 * kSkyHorizon, length(p - eyePosition_m)), 1.0);
    return;
  }
  vec3 beneath = seabedColour(seabedXz, seabedLit) + veil;
  fragColour = vec4(throughSurface(beneath, ray, n, sqrt(variance)), 1.0);
}
