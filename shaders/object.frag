#version 330 core
// Solid objects: their light and the water's effect on it come from object.vert; only
// the waterline is decided here, by the sign of the interpolated path under the surface
// (in the air a submerged vertex's terms would tint what is above the water).
in vec3 worldPosition;
in vec3 lit;
in float underwaterPath_m;
in vec3 waterTint;
in vec3 waterAdded;
out vec4 fragColour;

void main() {
  fragColour = vec4(underwaterPath_m > 0.0 ? lit * waterTint + waterAdded : lit, 1.0);
}
