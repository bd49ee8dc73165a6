// Checks on written figure files shared by the figure tests.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace buoysim::test {

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void expectPng(const std::filesystem::path& path) {
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const std::string bytes = readFile(path);
  static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  ASSERT_GE(bytes.size(), kSignature.size());
  for (std::size_t i = 0; i < kSignature.size(); ++i) {
    EXPECT_EQ(static_cast<unsigned char>(bytes[i]), kSignature[i]) << path << " byte " << i;
  }
  EXPECT_GT(bytes.size(), 20000u) << path << " is too small to hold a figure";
}

inline void expectSvg(const std::filesystem::path& path) {
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const std::string text = readFile(path);
  EXPECT_NE(text.find("<svg"), std::string::npos) << path;
  EXPECT_NE(text.find("</svg>"), std::string::npos) << path << " is not complete";
  EXPECT_GT(text.size(), 5000u) << path;
}

// No temporary files left behind in dir.
inline void expectNoTemporaries(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

}  // namespace buoysim::test
