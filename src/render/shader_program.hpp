// A GLSL program built from a vertex and a fragment shader file. Files may pull in
// shared code with `#include "file.glsl"`; compile and link errors are reported as
// "path:line:column: message" of the original files. A variant defines names (each as 1,
// after the #version line) for its files' #ifdefs: llvmpipe runs both sides of a branch,
// even one on a uniform, so work a frame may skip is left out of a variant instead.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "render/gl.hpp"

namespace buoysim {

class ShaderProgram {
 public:
  // Files are named relative to `directory`, e.g. ("scene.vert", "water.frag"); throws RenderError.
  ShaderProgram(const std::filesystem::path& directory, const std::string& vertexFile, const std::string& fragmentFile,
                const std::vector<std::string>& defines = {});
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  // Setters for the program in use; a uniform the compiler optimised out is ignored.
  void set(const char* name, float value) const;
  void set(const char* name, int value) const;
  void set(const char* name, const Eigen::Vector2f& value) const;
  void set(const char* name, const Eigen::Vector3f& value) const;
  void set(const char* name, const Eigen::Vector4f& value) const;
  void set(const char* name, const Eigen::Matrix4f& value) const;

 private:
  GLuint program_ = 0;
};

}  // namespace buoysim
