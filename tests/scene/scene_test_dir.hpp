// A fixture for scene tests that write files: each test gets a folder of its own (tests run
// in parallel, one process each) with a data/ folder for the tables a scene names; and what
// loading a scene says.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace buoysim::testing {

// What loading the scene at `path` with the --set `overrides` says: SceneError's text, or
// "loaded" when there was no error.
inline std::string loadingSays(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    loadScene(path, overrides);
  } catch (const SceneError& error) {
    return error.what();
  }
  return "loaded";
}

class SceneDirectoryTest : public ::testing::Test {
 protected:
  explicit SceneDirectoryTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info->name();  // a parameterised test's is "Name/Case"
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ = std::filesystem::temp_directory_path() / (prefix_ + name);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "data");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& text, const std::string& file = "scene.yaml") const {
    const std::filesystem::path path = dir_ / file;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string scenePath() const { return (dir_ / "scene.yaml").string(); }
  std::string dataPath(const std::string& name) const { return (dir_ / "data" / name).lexically_normal().string(); }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace buoysim::testing
