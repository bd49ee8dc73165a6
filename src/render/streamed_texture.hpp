// A mipmapped square 2-D texture rewritten every frame (the sea surface patch, the wind
// ripples). Two GL textures take turns, so that llvmpipe need not finish the last frame's
// drawing before this one's upload; the caller gives every mip level (llvmpipe's
// glGenerateMipmap of a float texture costs milliseconds).
#pragma once

#include <vector>

#include "render/gl.hpp"

namespace buoysim {

class StreamedTexture {
 public:
  // size: a power of two; format/type: of the uploaded texels (GL_RGBA, GL_FLOAT ...).
  StreamedTexture(int size, GLenum internalFormat, GLenum format, GLenum type, GLint wrap, GLint minFilter);
  ~StreamedTexture();
  StreamedTexture(const StreamedTexture&) = delete;
  StreamedTexture& operator=(const StreamedTexture&) = delete;

  // Uploads levels (level 0 size x size, each next half the side, down to 1 x 1) into the
  // next texture and binds it to texture unit `unit`.
  template <class Texel>
  void upload(const std::vector<std::vector<Texel>>& levels, int unit) {
    std::vector<const void*> data;
    for (const auto& level : levels) data.push_back(level.data());
    uploadLevels(data, unit);
  }

 private:
  void uploadLevels(const std::vector<const void*>& levels, int unit);

  int size_;
  GLenum format_;
  GLenum type_;
  GLuint textures_[2] = {0, 0};
  int turn_ = 0;
};

}  // namespace buoysim
