#version 330 core
// Solid objects: their light and the water's effect on it come from object.vert; decided
// here, per fragment: the waterline, by the sign of the interpolated depth below the
// surface (in the air a submerged vertex's terms would tint what is above the water), and,
// where object.vert found a crest between its vertices and the eye, which part of the
// triangle it hides (discarded: the sea drawn behind shows).
in vec3 worldPosition;
in vec3 lit;
in float depthBelow_m;
in float hidden;
in vec3 waterTint;
in vec3 waterAdded;
out vec4 fragColour;

void main() {
  if (hidden > 0.5) discard;
  fragColour = vec4(depthBelow_m > 0.0 ? lit * waterTint + waterAdded : lit, 1.0);
}
