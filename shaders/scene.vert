#version 330 core
// Meshes in world coordinates (metres), drawn as they are: the side view's section.
layout(location = 0) in vec3 position_m;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 clipFromWorld;
out vec3 worldPosition;
out vec3 worldNormal;
out vec4 vertexColour;
void main() {
  worldPosition = position_m;
  worldNormal = normal;
  vertexColour = colour;
  gl_Position = clipFromWorld * vec4(position_m, 1.0);
}
