#version 330 core
// A full-screen quad that draws the small background picture scaled up.
layout(location = 0) in vec2 ndcPosition;
out vec2 uv;
void main() {
  uv = 0.5 * ndcPosition + 0.5;
  gl_Position = vec4(ndcPosition, 0.0, 1.0);
}
