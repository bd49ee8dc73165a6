// Foam on the sea, for the shaders that draw the surface or look through it (water.frag,
// object.vert): the whitecaps (whitecap_foam.hpp) and the ring round a heaving hull, shown
// through foam's texture. Included after common.glsl.

uniform sampler2D foamPattern;    // foam's texture: thresholds spread evenly over [0, 1] (procedural_textures.hpp)
uniform float foamTile_m;         // its tile's side
uniform vec2 foamAlong;           // the waves' mean heading (world x, z): foam streaks along it
uniform vec4 hullFoam;            // the ring round a hull: world x, z of its axis, its radius (0: none), its strength

// Foam: white, lit by the sky and the sun (a diffuse scatterer).
const vec3 kFoamAlbedo = vec3(0.92, 0.95, 0.97);
const float kFoamFeature_m = 0.3;  // the scale of its texture's bubbles and rims
const float kFoamStreak = 2.5;

// The foam's cover at world (x, z): the whitecaps' (`whitecap`, from the foamCover texture
// at the pixel's scale) and the ring a heaving hull churns up round itself (falling off
// over a width that grows with its strength).
float foamCoverAt(vec2 xz, float whitecap) {
  float ring = 0.0;
  if (hullFoam.z > 0.0) {
    float width = hullFoam.z * (0.3 + 0.9 * hullFoam.w);
    float beyond = max(distance(xz, hullFoam.xy) - hullFoam.z, 0.0) / width;
    ring = hullFoam.w * max(1.0 - beyond, 0.0) * max(1.0 - beyond, 0.0);
  }
  return max(whitecap, ring);
}

// The foam shown at world (x, z) of cover c: where the pattern's threshold lies below c,
// with a soft edge, so that fading foam breaks up into lace and patches before it goes, and
// thin foam (a low cover) lets the water show through; seen from afar (footprint_m, a
// pixel's size there, beyond the pattern's scale) the pattern averages out and the cover
// itself is the foam's share of the pixel. Without WHITECAPS (the variant for a frame in
// which the sea breaks nowhere, and the objects' view of the surface above them) the foam
// is drawn without its texture, which spares llvmpipe a read for every pixel of the sea.
float foamShownSmooth(float c) {
  float shown = c * c;  // thick foam is white; as it thins (its cover falls) it turns to lace, then goes
  return shown * (0.5 + 0.45 * c);
}

float foamShown(vec2 xz, float c, float footprint_m) {
  float foam = foamShownSmooth(c);
#ifdef WHITECAPS
  // Streaks: the pattern drawn out kFoamStreak times along the waves' heading.
  vec2 streaked = vec2(dot(xz, foamAlong) / kFoamStreak, dot(xz, vec2(-foamAlong.y, foamAlong.x))) / foamTile_m;
  // The thresholds start above the soft edge's reach (0.1), so that water without cover
  // shows none: spread from 0, the pattern's lowest tenth would show as pale blotches
  // metres wide wherever the sea breaks somewhere in the frame.
  float threshold = 0.1 + 0.9 * texture(foamPattern, streaked).r;
  float near = smoothstep(threshold - 0.1, threshold + 0.04, c * c) * (0.5 + 0.45 * c);
  foam = mix(near, foam, smoothstep(0.5, 4.0, footprint_m / kFoamFeature_m));
#endif
  return foam;
}

// Foam lit by the sky and the sun on a surface of normal n.
vec3 foamLight(vec3 n) { return kFoamAlbedo * (0.62 + 0.45 * max(dot(n, sunDirection), 0.0)); }
