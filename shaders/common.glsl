// Shared by every scene program: sky, sun, the sea surface patch, the water's optics and
// the seabed. World frame: x = X (north), y UP (= -Z of the physics), z = Y (east).

uniform vec3 eyePosition_m;
uniform vec3 viewForward;         // unit; every ray's direction in the orthographic views
uniform int orthographic;         // 1: the side and plan views (parallel rays)
uniform int sideView;             // 1: the side view's X-Z section, a diagram
uniform vec3 sunDirection;        // unit vector towards the sun
uniform float depth_m;            // h: the seabed is the plane y = -h
uniform sampler2D surfacePatch;   // (eta, d eta/dX, d eta/dY, slope^2) of the sea, metres up (SurfacePatch)
uniform vec2 surfaceUvScale;      // its texture coordinates: world (x, z) * scale + offset
uniform vec2 surfaceUvOffset;
uniform float reliefScale;        // 1: the sea's mesh is lifted to the surface; 0: it lies at the mean level
uniform vec2 reliefReach_m;       // from the eye: the relief in full out to x, gone beyond y
uniform float crestTop_m;         // the highest drawn crest (above it no ray meets the water)
uniform float troughBottom_m;     // the lowest drawn trough (below it all is water)
uniform float steepestSlope;      // of the sea's mesh: a ray rising more steeply never meets it again
uniform float slopeGain;          // how much the resolved swell's shading slopes are tilted (>= 1)
uniform float unresolvedVariance; // slope variance of the waves too short for the patch
uniform sampler2D foamCover;      // the whitecaps' cover of the surface, 0 to 1 (whitecap_foam.hpp; foam.glsl)
uniform sampler2D seabedPattern;  // grey sand, 1 = bright (procedural_textures.hpp)
uniform float seabedTile_m;       // its tile's side on the seabed
uniform sampler2D ripplePattern;  // wind ripples' slopes and squared slope, coded (wind_ripples.hpp)
uniform float rippleSlope;        // their r.m.s. slope
uniform float rippleRange;        // the code's largest slope
uniform float rippleTile_m;       // their tile's side on the sea
uniform vec3 anchorPosition_m;    // centre of the anchor's contact shadow on the seabed
uniform float anchorShadow_m;     // its radius

const vec3 kSkyZenith = vec3(0.25, 0.47, 0.78);
const vec3 kSkyHorizon = vec3(0.80, 0.87, 0.94);
const vec3 kSunColour = vec3(1.00, 0.95, 0.85);
// Clear ocean water, clearer than most so that a 60 m seabed shows: a view ray's light of
// each colour is attenuated over these path lengths (red first), and deep water glows
// kWaterBody. Sunlight going down, scattered mostly forwards, is attenuated half as fast.
const vec3 kWaterExtinction = vec3(1.0 / 40.0, 1.0 / 120.0, 1.0 / 170.0);
const vec3 kWaterBody = vec3(0.02, 0.11, 0.19);
const vec3 kSectionShallow = vec3(0.36, 0.62, 0.70);
const vec3 kSectionDeep = vec3(0.13, 0.33, 0.45);
const vec3 kSand = vec3(0.86, 0.80, 0.64);
// Swell of a degree or two of slope would not read at video resolution: the shading
// normals tilt slopeGain times the true slope (up to 6 for a gentle swell, 1 for a sea
// steep enough to read: frame_renderer.cpp; the surface's height itself is true), and the
// light coming up out of the water follows their tilt towards the sun, as hill shading
// does on a map (hillShading).
const float kSlopeShading = 1.8;
// The glint of the sun on a smooth facet: its angular width (radians, the sun's disc
// blurred) and peak brightness per unit of Fresnel reflectance.
const float kGlintWidth = 0.035;
const float kGlintPeak = 30.0;

// The sky's blue away from the sun: what the sea reflects (its glint stands for the sun).
vec3 skyGradient(vec3 direction) {
  return mix(kSkyHorizon, kSkyZenith, sqrt(max(direction.y, 0.0)));
}

vec3 skyColour(vec3 direction) {
  float toSun = max(dot(direction, sunDirection), 0.0);
  return skyGradient(direction) + kSunColour * (0.25 * pow(toSun, 8.0) + 0.6 * pow(toSun, 600.0));
}

vec2 patchUv(vec2 xz) { return xz * surfaceUvScale + surfaceUvOffset; }

// The waves fade out over the patch's outer fifth; beyond it the sea is flat.
float patchFade(vec2 uv) {
  vec2 edge = min(uv, 1.0 - uv);
  return smoothstep(0.0, 0.2, min(edge.x, edge.y));
}

// (eta, slopes) at world (x, z) at the texels' own resolution: the waterline, the grid.
vec3 surfaceExact(vec2 xz) {
  vec2 uv = patchUv(xz);
  return textureLod(surfacePatch, uv, 0.0).xyz * patchFade(uv);
}

float surfaceY(vec2 xz) { return surfaceExact(xz).x; }

// How much of the relief the sea's mesh carries at world (x, z): all of it near the eye; far
// away, where a crest stands less than a few pixels above the water round it, none (its
// outline would alias into steps along the horizon: the slopes carry the waves there).
float reliefWeight(vec2 xz) {
  float distance_m = orthographic == 1 ? 0.0 : length(xz - eyePosition_m.xz);
  return reliefScale * (1.0 - smoothstep(reliefReach_m.x, reliefReach_m.y, distance_m));
}

// The height of the sea's mesh where it is drawn finest (water.vert): what hides what lies
// behind a crest.
float meshY(vec2 xz) { return reliefWeight(xz) * surfaceY(xz); }

// The shading normal of a surface sample (eta, d eta/dX, d eta/dY); world z is Y.
vec3 surfaceNormal(vec3 sample) { return normalize(vec3(-slopeGain * sample.y, 1.0, -slopeGain * sample.z)); }


// Unit direction of the view ray from the eye through p.
vec3 viewRay(vec3 p) { return orthographic == 1 ? viewForward : normalize(p - eyePosition_m); }

// Schlick's approximation for water (n = 1.33).
float fresnel(float cosIncidence) {
  float m = 1.0 - clamp(cosIncidence, 0.0, 1.0);
  float m2 = m * m;
  return 0.02 + 0.98 * m2 * m2 * m;
}

// Colour c seen through path_m of water: attenuated, and veiled by the water's own glow.
vec3 waterPath(vec3 c, float path_m) {
  vec3 transmitted = exp(-path_m * kWaterExtinction);
  return c * transmitted + kWaterBody * (1.0 - transmitted);
}

// Sunlight left at a depth below the surface: red is absorbed first.
vec3 sunlightAt(float depthBelow_m) { return exp(-0.5 * max(depthBelow_m, 0.0) * kWaterExtinction); }

// Colour of the water body itself in the side (section) view.
vec3 sectionColour(float depthBelow_m) {
  return mix(kSectionShallow, kSectionDeep, 1.0 - exp(-depthBelow_m / 30.0));
}

// The seabed's light at world (x, z) but for its fine pattern: sunlit sand, at the depth
// of the seabed, its coarse pattern (so that the tiles of the fine one do not repeat
// visibly). It varies over tens of metres: water.vert evaluates it per vertex.
vec3 seabedLight(vec2 xz) {
  float coarse = textureLod(seabedPattern, 0.187 * xz / seabedTile_m + vec2(0.31, 0.67), 3.0).r;
  // Sunlit sand is much brighter than the sky-lit water above it.
  float light = 1.6 * (0.45 + 0.65 * max(sunDirection.y, 0.0));
  return kSand * ((0.6 + 0.55 * coarse) * light) * sunlightAt(depth_m);
}

// The seabed at world (x, z), lit: the fine pattern of the sand over its light, darkened in
// the anchor's contact shadow.
vec3 seabedColour(vec2 xz, vec3 light) {
  vec2 fromAnchor = (xz - anchorPosition_m.xz) / anchorShadow_m;
  float inShadow = max(1.0 - 0.5 * dot(fromAnchor, fromAnchor), 0.0);
  return light * (texture(seabedPattern, xz / seabedTile_m).r * (1.0 - 0.6 * inShadow * inShadow));
}

// The surface where the eye's (downward, unit) ray meets it, of normal n: its reflection of
// the sky and the sun's glint (rgb), and Fresnel's reflectance (a); what lies beneath shows
// through with 1 - a. `rough` is the r.m.s. (shading) slope of the waves too small to show
// at this pixel. Rays are not bent at the surface, so that the seabed and the objects drawn
// over it stay in register.
vec4 surfaceOptics(vec3 ray, vec3 n, float rough) {
  // The unresolved facets turn towards the eye: they keep the incidence off grazing and
  // reflect sky from higher up, so the far sea does not mirror the horizon and melt into it.
  float cosIncidence = dot(n, -ray);
  float f = fresnel(sqrt(cosIncidence * cosIncidence + 2.0 * rough * rough));
  vec3 mirror = reflect(ray, n);
  vec3 reflected = normalize(vec3(mirror.x, sqrt(mirror.y * mirror.y + 4.0 * rough * rough), mirror.z));
  // The sun's glint: a lobe widened (and dimmed) by the unresolved facets, which tilt the
  // reflection by twice their slope.
  float spread = kGlintWidth * kGlintWidth + 4.0 * rough * rough;
  float offSun = 2.0 * (1.0 - max(dot(mirror, sunDirection), 0.0));  // ~ angle^2
  vec3 glint = kSunColour * (kGlintPeak * f * kGlintWidth * kGlintWidth / spread) * exp(-offSun / (2.0 * spread));
  return vec4(f * skyGradient(reflected) + glint, f);
}

// The brightening of the light from beneath where the swell (normal n) faces the sun.
float hillShading(vec3 n) { return 1.0 + kSlopeShading * (dot(n, sunDirection) - sunDirection.y); }

// Diffuse + ambient + a little specular light on a surface at p with normal n, in full
// sunlight (under water the caller dims it: sunlightAt).
vec3 shade(vec3 albedo, vec3 p, vec3 n, float shininess) {
  vec3 toEye = -viewRay(p);
  float diffuse = max(dot(n, sunDirection), 0.0);
  float sky = 0.5 + 0.5 * n.y;  // hemispherical sky light
  // A soft fill from the eye's side (light off the sea and the sky behind it): the buoy and
  // the rope read even where the camera looks towards the sun.
  float fill = max(dot(n, toEye), 0.0);
  vec3 halfway = normalize(sunDirection + toEye);
  float specular = shininess > 0.0 ? pow(max(dot(n, halfway), 0.0), shininess) : 0.0;
  return albedo * (0.26 + 0.22 * sky + 0.6 * diffuse + 0.3 * fill) + 0.35 * specular * kSunColour;
}
