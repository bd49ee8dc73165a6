#version 330 core
// Solid objects: lit by sun and sky, seen through the water when submerged.
#include "common.glsl"
in vec3 worldPosition;
in vec3 worldNormal;
in vec4 vertexColour;
uniform float emission;   // 0 = lit, 1 = glows in its own colour (the buoy's light)
uniform float shininess;  // Phong exponent; 0 = matte
out vec4 fragColour;
void main() {
  vec3 n = normalize(worldNormal);
  vec3 lit = mix(shade(vertexColour.rgb, worldPosition, n, shininess), vertexColour.rgb, emission);
  fragColour = vec4(seenFromEye(lit, worldPosition), 1.0);
}
