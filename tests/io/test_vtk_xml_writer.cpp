// VTK XML files: every appended array is vtkZLibDataCompressor's layout (a UInt64 header of
// block count, block size, last block's size, compressed sizes; then the zlib blocks), which
// zlib itself must decompress back to the bytes given, across block boundaries too. (ParaView's
// own readers read the files back in tests/python/test_vtk_export.py.)
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/vtk_xml_writer.hpp"

namespace buoysim {
namespace {

namespace fs = std::filesystem;

std::uint64_t word(const std::string& bytes, std::size_t at) {
  std::uint64_t value = 0;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}

struct Decoded {
  std::vector<std::uint64_t> header;
  std::string data;
};

// Inflates the array at offset of the appended section as a reader does.
Decoded decode(const std::string& appended, std::size_t offset) {
  Decoded decoded;
  const std::uint64_t blocks = word(appended, offset);
  for (std::uint64_t k = 0; k < 3 + blocks; ++k) decoded.header.push_back(word(appended, offset + 8 * k));
  std::size_t at = offset + 8 * (3 + blocks);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const bool last = b + 1 == blocks;
    const std::uint64_t size = last && decoded.header[2] != 0 ? decoded.header[2] : decoded.header[1];
    std::string block(size, '\0');
    uLongf length = static_cast<uLongf>(size);
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &length,
                         reinterpret_cast<const Bytef*>(appended.data() + at), static_cast<uLong>(decoded.header[3 + b])),
              Z_OK);
    EXPECT_EQ(length, size);
    decoded.data += block;
    at += decoded.header[3 + b];
  }
  return decoded;
}

TEST(VtkXmlWriter, AppendedArraysAreZlibBlocksOfVtksLayout) {
  const fs::path path = fs::temp_directory_path() / ("buoysim_vtk_" + std::to_string(::getpid()) + ".vtp");
  std::vector<double> large(10000);  // 80000 bytes: two full 32768-byte blocks and a part
  for (std::size_t i = 0; i < large.size(); ++i) large[i] = 0.001 * static_cast<double>(i * i % 977);
  const std::vector<std::int64_t> small{0, 1, 2};

  VtkXmlFile file("PolyData");
  const std::string first = file.array("values", large, 2);
  const std::string second = file.array("ids & <names>", small);
  EXPECT_NE(first.find(R"(type="Float64" Name="values" NumberOfComponents="2" NumberOfTuples="5000")"),
            std::string::npos);
  EXPECT_NE(second.find(R"(Name="ids &amp; &lt;names&gt;")"), std::string::npos);
  file.write(path, "<Piece/>");

  std::stringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  const std::string contents = text.str();
  fs::remove(path);
  EXPECT_EQ(contents.rfind(R"(<?xml version="1.0"?>)", 0), 0u);
  EXPECT_NE(contents.find(R"(byte_order="LittleEndian" header_type="UInt64" compressor="vtkZLibDataCompressor")"),
            std::string::npos);
  const std::size_t start = contents.find("<AppendedData encoding=\"raw\">\n_");
  ASSERT_NE(start, std::string::npos);
  const std::string appended = contents.substr(start + std::strlen("<AppendedData encoding=\"raw\">\n_"));

  std::smatch offset;
  ASSERT_TRUE(std::regex_search(second, offset, std::regex("offset=\"([0-9]+)\"")));
  EXPECT_NE(first.find("offset=\"0\""), std::string::npos);
  const Decoded values = decode(appended, 0);
  EXPECT_EQ(values.header[0], 3u);
  EXPECT_EQ(values.header[1], 32768u);
  EXPECT_EQ(values.header[2], 80000u - 2 * 32768u);
  ASSERT_EQ(values.data.size(), large.size() * sizeof(double));
  EXPECT_EQ(std::memcmp(values.data.data(), large.data(), values.data.size()), 0);

  const Decoded ids = decode(appended, std::stoul(offset[1]));
  EXPECT_EQ(ids.header[0], 1u);
  EXPECT_EQ(ids.header[2], 24u);
  EXPECT_EQ(std::memcmp(ids.data.data(), small.data(), 24), 0);
}

}  // namespace
}  // namespace buoysim
