// Sweep files written into a temporary folder for the tests, on the paper's scene.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace buoysim::test {

inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("buoysim_test_figures_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A sweep file in dir whose scene is the repository's paper.yaml (tests run from the root).
inline std::filesystem::path writeSweepFile(const std::filesystem::path& dir, const std::string& body) {
  const std::filesystem::path path = dir / "test.sweep.yaml";
  std::ofstream(path) << "name: test_sweep\nscene: " << std::filesystem::absolute("scenes/paper.yaml").string()
                      << "\n" << body;
  return path;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace buoysim::test
