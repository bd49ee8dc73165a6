#version 330 core
// A lantern's glow, added onto the picture (blending ONE, ONE): its colour times
// (1 - (r / R)^2)^3 at r from the lamp, smooth down to nothing at the halo's radius R.
in vec3 worldPosition;
in vec4 glowColour;
uniform vec3 haloCentre_m;
uniform float haloRadius_m;
out vec4 fragColour;

void main() {
  vec3 offset = (worldPosition - haloCentre_m) / haloRadius_m;
  float glow = pow(max(1.0 - dot(offset, offset), 0.0), 3.0);
  fragColour = vec4(glowColour.rgb * glowColour.a * glow, 0.0);
}
