// A GLSL program built from a vertex and a fragment shader file. Files may pull in
// shared code with `#include "file.glsl"`; compile and link errors are reported as
// "path:line:column: message" of the original files.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "render/gl.hpp"

namespace buoysim {

class ShaderProgram {
 public:
  // Files are named relative to `directory`, e.g. ("scene.vert", "water.frag"); throws RenderError.
  ShaderProgram(const std::filesystem::path& directory, const std::string& vertexFile, const std::string& fragmentFile);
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
