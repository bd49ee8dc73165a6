// A grey pattern (procedural_textures.hpp) made an OpenGL texture that tiles the plane.
#pragma once

#include <cstdint>
#include <vector>

#include "render/gl.hpp"

namespace buoysim {

// The sand's and the ripples' mip levels are not blended: it halves the texels fetched, and
// under the water's veil and the ripples' motion the level changes do not show.
constexpr GLint kPatternFilter = GL_LINEAR_MIPMAP_NEAREST;

// size x size bytes as a repeating, mipmapped GL_R8 texture (bound to the active unit); the
// caller deletes it.
GLuint patternTexture(const std::vector<std::uint8_t>& texels, int size);

}  // namespace buoysim
