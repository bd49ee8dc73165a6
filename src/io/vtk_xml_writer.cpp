#include "io/vtk_xml_writer.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.hpp"

namespace buoysim {

namespace {

constexpr std::size_t kBlockBytes = 32768;  // vtkZLibDataCompressor's default block size

void appendWord(std::string& out, std::uint64_t value) {
  char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);  // little-endian hosts only: see byte_order below
  out.append(bytes, sizeof value);
}

// The header and the compressed blocks of one array.
std::string compressedBlocks(const void* data, std::size_t bytes) {
  const auto* input = static_cast<const Bytef*>(data);
  const std::size_t blocks = (bytes + kBlockBytes - 1) / kBlockBytes;
  std::vector<std::string> compressed(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t size = std::min(kBlockBytes, bytes - b * kBlockBytes);
    uLongf length = compressBound(static_cast<uLong>(size));
    compressed[b].resize(length);
    const int status = compress2(reinterpret_cast<Bytef*>(compressed[b].data()), &length, input + b * kBlockBytes,
                                 static_cast<uLong>(size), Z_DEFAULT_COMPRESSION);
    if (status != Z_OK) throw std::runtime_error(fmt::format("zlib compress2 failed with status {}", status));
    compressed[b].resize(length);
  }
  std::string out;
  appendWord(out, blocks);
  appendWord(out, kBlockBytes);
  appendWord(out, bytes % kBlockBytes);
  for (const std::string& block : compressed) appendWord(out, block.size());
  for (const std::string& block : compressed) out += block;
  return out;
}

}  // namespace

static_assert(std::endian::native == std::endian::little, "the files say byte_order=\"LittleEndian\"");

VtkXmlFile::VtkXmlFile(std::string dataSetType) : dataSetType_(std::move(dataSetType)) {}

std::string VtkXmlFile::appendArray(const std::string& name, const char* type, const void* data, std::size_t bytes,
                                    std::size_t tuples, int components) {
  const std::size_t offset = appended_.size();
  appended_ += compressedBlocks(data, bytes);
  // NumberOfTuples: field data (not tied to points or cells) is read by it.
  return fmt::format(
      R"(<DataArray type="{}" Name="{}" NumberOfComponents="{}" NumberOfTuples="{}" format="appended" offset="{}"/>)",
      type, xmlEscaped(name), components, tuples, offset);
}

std::string VtkXmlFile::array(const std::string& name, std::span<const double> values, int components) {
  return appendArray(name, "Float64", values.data(), values.size_bytes(),
                     values.size() / static_cast<std::size_t>(components), components);
}

std::string VtkXmlFile::array(const std::string& name, std::span<const float> values, int components) {
  return appendArray(name, "Float32", values.data(), values.size_bytes(),
                     values.size() / static_cast<std::size_t>(components), components);
}

std::string VtkXmlFile::array(const std::string& name, std::span<const std::int64_t> values, int components) {
  return appendArray(name, "Int64", values.data(), values.size_bytes(),
                     values.size() / static_cast<std::size_t>(components), components);
}

void VtkXmlFile::write(const std::filesystem::path& path, const std::string& body,
                       const std::string& dataSetAttributes) const {
  std::string text = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"{0}\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<{0}{1}{2}>\n{3}\n</{0}>\n"
      "<AppendedData encoding=\"raw\">\n_",
      dataSetType_, dataSetAttributes.empty() ? "" : " ", dataSetAttributes, body);
  text += appended_;
  text += "\n</AppendedData>\n</VTKFile>\n";
  writeFileAtomicallyUnsynced(path, text);
}

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace buoysim
