#include "render/streamed_texture.hpp"

#include <cmath>

#include "render/render_error.hpp"

namespace buoysim {

StreamedTexture::StreamedTexture(int size, GLenum internalFormat, GLenum format, GLenum type, GLint wrap,
                                 GLint minFilter)
    : size_(size), format_(format), type_(type) {
  glGenTextures(2, textures_);
  for (const GLuint texture : textures_) {
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexStorage2D(GL_TEXTURE_2D, static_cast<GLsizei>(std::log2(size)) + 1, internalFormat, size, size);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  }
  throwOnGlError("streamed texture creation");
}

StreamedTexture::~StreamedTexture() { glDeleteTextures(2, textures_); }

void StreamedTexture::uploadLevels(const std::vector<const void*>& levels, int unit) {
  turn_ = 1 - turn_;
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D, textures_[turn_]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  int side = size_;
  for (std::size_t level = 0; level < levels.size() && side >= 1; ++level, side /= 2) {
    glTexSubImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), 0, 0, side, side, format_, type_, levels[level]);
  }
}

}  // namespace buoysim
