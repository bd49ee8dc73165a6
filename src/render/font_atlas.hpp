// Glyphs of TrueType fonts (DejaVu) rasterised once by stb_truetype into one texture,
// at a few pixel sizes ("faces"), for crisp anti-aliased overlay text.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string_view>
#include <vector>

#include "render/gl.hpp"
#include "render/overlay_batch.hpp"

namespace buoysim {

struct FontFaceSpec {
  std::filesystem::path file;  // a .ttf
  float pixelHeight;           // ascender to descender, in pixels
};

class FontAtlas {
 public:
  explicit FontAtlas(const std::vector<FontFaceSpec>& faces);  // throws RenderError
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  float ascent_px(int face) const { return faces_[static_cast<std::size_t>(face)].ascent_px; }
  float lineHeight_px(int face) const { return faces_[static_cast<std::size_t>(face)].lineHeight_px; }
  float measure_px(int face, std::string_view utf8) const;
  // Lays out UTF-8 text with its baseline at (x, baselineY); returns the pen's end x.
  float appendText(int face, float x_px, float baselineY_px, std::string_view utf8, const Eigen::Vector4f& colour,
                   OverlayBatch& batch) const;
  void bind(int textureUnit) const;

 private:
  // Where a glyph sits in the atlas and how to place it relative to the pen (pixels).
  struct Glyph {
    float atlasX0, atlasY0, atlasX1, atlasY1;
    float offsetX0, offsetY0, offsetX1, offsetY1;
    float advance;
  };
  struct Face {
    float ascent_px = 0.0f;
    float lineHeight_px = 0.0f;
    std::vector<Glyph> glyphs;  // one per entry of the atlas' code point list
  };
  const Glyph& glyph(int face, char32_t codepoint) const;

  std::vector<Face> faces_;
  int atlasSize_px_ = 0;
  GLuint texture_ = 0;
};

}  // namespace buoysim
