#include "render/font_atlas.hpp"

#include <fmt/core.h>
#include <stb_truetype.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "render/render_error.hpp"

namespace buoysim {

namespace {

// Printable ASCII, then the few symbols the overlay uses (degree, middle dot, minus, micro).
std::vector<int> codepoints() {
  std::vector<int> list;
  for (int c = 32; c < 127; ++c) list.push_back(c);
  list.insert(list.end(), {0xB0, 0xB7, 0x2212, 0xB5, 0x2248, 0x2191});
  return list;
}
const std::vector<int>& atlasCodepoints() {
  static const std::vector<int> list = codepoints();
  return list;
}

std::vector<unsigned char> readFont(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw RenderError(fmt::format("cannot read font '{}' (Debian package fonts-dejavu-core)", file.string()));
  }
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Decodes one UTF-8 code point at text[i] and advances i; invalid bytes become '?'.
char32_t nextCodepoint(std::string_view text, std::size_t& i) {
  const auto byte = static_cast<unsigned char>(text[i++]);
  int extra = byte < 0x80 ? 0 : (byte >> 5) == 0x6 ? 1 : (byte >> 4) == 0xE ? 2 : (byte >> 3) == 0x1E ? 3 : -1;
  if (extra < 0) return U'?';
  char32_t codepoint = extra == 0 ? byte : byte & (0x3F >> extra);
  for (; extra > 0 && i < text.size(); --extra) codepoint = (codepoint << 6) | (static_cast<unsigned char>(text[i++]) & 0x3F);
  return codepoint;
}

}  // namespace

FontAtlas::FontAtlas(const std::vector<FontFaceSpec>& faces) {
  std::vector<std::vector<unsigned char>> fontData;
  for (const auto& spec : faces) fontData.push_back(readFont(spec.file));
  const auto& list = atlasCodepoints();
  for (atlasSize_px_ = 512; atlasSize_px_ <= 4096; atlasSize_px_ *= 2) {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(atlasSize_px_) * atlasSize_px_);
    stbtt_pack_context pack;
    if (!stbtt_PackBegin(&pack, pixels.data(), atlasSize_px_, atlasSize_px_, 0, 1, nullptr)) {
      throw RenderError("stb_truetype could not start packing the font atlas");
    }
    stbtt_PackSetOversampling(&pack, 2, 2);
    std::vector<std::vector<stbtt_packedchar>> packed(faces.size(), std::vector<stbtt_packedchar>(list.size()));
    bool fits = true;
    for (std::size_t f = 0; f < faces.size() && fits; ++f) {
      stbtt_pack_range range{};
      range.font_size = faces[f].pixelHeight;
      range.array_of_unicode_codepoints = const_cast<int*>(list.data());
      range.num_chars = static_cast<int>(list.size());
      range.chardata_for_range = packed[f].data();
      fits = stbtt_PackFontRanges(&pack, fontData[f].data(), 0, &range, 1) != 0;
    }
    stbtt_PackEnd(&pack);
    if (!fits) continue;
    faces_.clear();
    for (std::size_t f = 0; f < faces.size(); ++f) {
      Face face;
      float ascent = 0.0f, descent = 0.0f, lineGap = 0.0f;
      stbtt_GetScaledFontVMetrics(fontData[f].data(), 0, faces[f].pixelHeight, &ascent, &descent, &lineGap);
      face.ascent_px = ascent;
      face.lineHeight_px = ascent - descent + lineGap;
      for (const auto& c : packed[f]) {
        face.glyphs.push_back({static_cast<float>(c.x0), static_cast<float>(c.y0), static_cast<float>(c.x1),
                               static_cast<float>(c.y1), c.xoff, c.yoff, c.xoff2, c.yoff2, c.xadvance});
      }
      faces_.push_back(std::move(face));
    }
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlasSize_px_, atlasSize_px_, 0, GL_RED, GL_UNSIGNED_BYTE, pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    throwOnGlError("font atlas upload");
    return;
  }
  throw RenderError("the overlay's fonts do not fit a 4096 x 4096 atlas; reduce the resolution");
}

FontAtlas::~FontAtlas() { glDeleteTextures(1, &texture_); }

const FontAtlas::Glyph& FontAtlas::glyph(int face, char32_t codepoint) const {
  const auto& list = atlasCodepoints();
  auto found = std::find(list.begin(), list.end(), static_cast<int>(codepoint));
  if (found == list.end()) found = std::find(list.begin(), list.end(), static_cast<int>('?'));
  return faces_[static_cast<std::size_t>(face)].glyphs[static_cast<std::size_t>(found - list.begin())];
}

float FontAtlas::measure_px(int face, std::string_view utf8) const {
  float width = 0.0f;
  for (std::size_t i = 0; i < utf8.size();) width += glyph(face, nextCodepoint(utf8, i)).advance;
  return width;
}

float FontAtlas::appendText(int face, float x_px, float baselineY_px, std::string_view utf8,
                            const Eigen::Vector4f& colour, OverlayBatch& batch) const {
  const float scale = 1.0f / static_cast<float>(atlasSize_px_);
  float pen = x_px;
  for (std::size_t i = 0; i < utf8.size();) {
    const Glyph& g = glyph(face, nextCodepoint(utf8, i));
    if (g.atlasX1 > g.atlasX0) {
      batch.addGlyph({pen + g.offsetX0, baselineY_px + g.offsetY0}, {pen + g.offsetX1, baselineY_px + g.offsetY1},
                     {g.atlasX0 * scale, g.atlasY0 * scale}, {g.atlasX1 * scale, g.atlasY1 * scale}, colour);
    }
    pen += g.advance;
  }
  return pen;
}

void FontAtlas::bind(int textureUnit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + textureUnit));
  glBindTexture(GL_TEXTURE_2D, texture_);
}

}  // namespace buoysim
