#version 330 core
// The side view's cut through the sea: water shaded by depth above the seabed, sand below.
#include "common.glsl"
in vec3 worldPosition;
in vec3 worldNormal;
in vec4 vertexColour;
out vec4 fragColour;
void main() {
  // The cut lies in the plane Y = 0 (world z = 0), whatever z it is drawn at.
  float depthBelow = surfaceY(vec2(worldPosition.x, 0.0)) - worldPosition.y;
  vec3 water = sectionColour(depthBelow);
  vec3 sand = mix(kSand, sectionColour(depth_m), 0.3);
  float inSand = step(depth_m, -worldPosition.y);
  fragColour = vec4(mix(water, sand, inSand), 1.0);
}
