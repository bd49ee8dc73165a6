#version 330 core
in vec3 skyRgb;
out vec4 fragColour;
void main() {
  fragColour = vec4(skyRgb, 1.0);
}
