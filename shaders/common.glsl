// Shared by every scene program: sky, sun, the water's optics and the underwater look.
// World frame: x = X (right, wave direction), y UP (= -Z of the physics), z across.

uniform vec3 eyePosition_m;
uniform vec3 sunDirection;           // unit vector towards the sun
uniform int sideView;                // 1: orthographic X-Z section; 0: perspective
uniform float depth_m;               // h: the seabed is the plane y = -h
uniform float visibility_m;          // underwater attenuation length along a view ray
uniform sampler1D surfaceElevation;  // eta(x) of the physics' Airy field, metres up
uniform vec2 surfaceRange_m;         // x of its first and last texel

const vec3 kSkyZenith = vec3(0.25, 0.47, 0.78);
const vec3 kSkyHorizon = vec3(0.80, 0.87, 0.94);
const vec3 kSunColour = vec3(1.00, 0.95, 0.85);
const vec3 kWaterFog = vec3(0.09, 0.36, 0.45);      // in-scattered light of clear open water
const vec3 kSectionShallow = vec3(0.36, 0.62, 0.70);
const vec3 kSectionDeep = vec3(0.13, 0.33, 0.45);
const vec3 kSand = vec3(0.80, 0.74, 0.58);

vec3 skyColour(vec3 direction) {
  float up = max(direction.y, 0.0);
  vec3 sky = mix(kSkyHorizon, kSkyZenith, pow(up, 0.45));
  float toSun = max(dot(direction, sunDirection), 0.0);
  return sky + kSunColour * (0.25 * pow(toSun, 8.0) + 0.6 * pow(toSun, 600.0));
}

// The free surface's height above the mean level at x; flat outside the sampled range.
float surfaceY(float x) {
  float s = (x - surfaceRange_m.x) / (surfaceRange_m.y - surfaceRange_m.x);
  if (s < 0.0 || s > 1.0) return 0.0;
  return texture(surfaceElevation, s).r;
}

// Schlick's approximation for water (n = 1.33).
float fresnel(float cosIncidence) {
  return 0.02 + 0.98 * pow(1.0 - clamp(cosIncidence, 0.0, 1.0), 5.0);
}

// Sunlight left at a depth below the surface: red is absorbed first.
vec3 underwaterLight(float depthBelow_m) {
  return exp(-max(depthBelow_m, 0.0) / vec3(70.0, 140.0, 190.0));
}

// Colour of the water body itself in the side (section) view.
vec3 sectionColour(float depthBelow_m) {
  return mix(kSectionShallow, kSectionDeep, 1.0 - exp(-depthBelow_m / 30.0));
}

// Diffuse + ambient + a little specular light on a surface at p with normal n.
vec3 shade(vec3 albedo, vec3 p, vec3 n, float shininess) {
  // The side view is a diagram: its colours stay true at depth (only a light tint).
  float depthBelow = surfaceY(p.x) - p.y;
  vec3 light = depthBelow > 0.0 && sideView == 0 ? underwaterLight(depthBelow) : vec3(1.0);
  vec3 toEye = sideView == 1 ? vec3(0.0, 0.0, 1.0) : normalize(eyePosition_m - p);
  float diffuse = max(dot(n, sunDirection), 0.0);
  float sky = 0.5 + 0.5 * n.y;  // hemispherical sky light
  vec3 halfway = normalize(sunDirection + toEye);
  float specular = shininess > 0.0 ? pow(max(dot(n, halfway), 0.0), shininess) : 0.0;
  return light * (albedo * (0.30 + 0.25 * sky + 0.65 * diffuse) + 0.35 * specular * kSunColour);
}

// What reaches the eye from a point p of colour c, after the water between them: fog
// along the submerged part of the ray and, where the ray crosses the surface, the sky's
// reflection (the surface is taken flat there: the waves' slopes are a few degrees).
vec3 throughWater(vec3 c, vec3 p) {
  float surface = surfaceY(p.x);
  if (sideView == 1) {
    float depthBelow = surface - p.y;
    return depthBelow > 0.0 ? mix(c, sectionColour(depthBelow), 0.12) : c;
  }
  bool pointUnder = p.y < surface;
  bool eyeUnder = eyePosition_m.y < surface;
  if (!pointUnder && !eyeUnder) return c;
  vec3 ray = p - eyePosition_m;
  float rayLength = length(ray);
  float submerged = rayLength;
  if (pointUnder != eyeUnder) {
    float below = pointUnder ? surface - p.y : surface - eyePosition_m.y;
    submerged = rayLength * below / max(abs(ray.y), 1e-4);
  }
  vec3 fogged = mix(kWaterFog, c, exp(-submerged / visibility_m));
  if (pointUnder && !eyeUnder) {
    vec3 direction = ray / rayLength;
    float f = fresnel(-direction.y);
    return mix(fogged, skyColour(reflect(direction, vec3(0.0, 1.0, 0.0))), f);
  }
  return fogged;
}
