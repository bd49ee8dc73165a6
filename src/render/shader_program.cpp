#include "render/shader_program.hpp"

#include <fmt/core.h>

#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

#include "render/render_error.hpp"

namespace buoysim {

namespace {

// Source text with includes expanded, and the file behind each GLSL source-string number
// (set with `#line line source` so the compiler's log points into the right file).
struct ExpandedSource {
  std::string text;
  std::vector<std::filesystem::path> files;
};

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw RenderError(fmt::format("cannot read shader file '{}'", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expandInto(ExpandedSource& out, const std::filesystem::path& path, int depth,
                const std::vector<std::string>& defines = {}) {
  if (depth > 8) throw RenderError(fmt::format("{}: #include nested too deeply", path.string()));
  const int sourceNumber = static_cast<int>(out.files.size());
  out.files.push_back(path);
  static const std::regex includeLine(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  std::istringstream lines(readFile(path));
  std::string line;
  int lineNumber = 0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    std::smatch match;
    if (std::regex_match(line, match, includeLine)) {
      const auto included = path.parent_path() / match[1].str();
      out.text += fmt::format("#line 1 {}\n", out.files.size());
      expandInto(out, included, depth + 1);
      out.text += fmt::format("#line {} {}\n", lineNumber + 1, sourceNumber);
    } else {
      out.text += line;
      out.text += '\n';
      // The variant's defines go right after the #version line, which must come first.
      if (lineNumber == 1 && !defines.empty()) {
        for (const std::string& name : defines) out.text += fmt::format("#define {} 1\n", name);
        out.text += fmt::format("#line 2 {}\n", sourceNumber);
      }
    }
  }
}

// Mesa logs "S:L(C): error: ..."; rewrite each such line as "file:L:C: error: ...".
std::string mapLog(const std::string& log, const ExpandedSource& source) {
  static const std::regex mesaLine(R"(^(\d+):(\d+)\((\d+)\): (.*)$)");
  std::istringstream lines(log);
  std::string line;
  std::string mapped;
  while (std::getline(lines, line)) {
    std::smatch match;
    if (std::regex_match(line, match, mesaLine)) {
      const auto number = static_cast<std::size_t>(std::stoul(match[1].str()));
      const std::string file = number < source.files.size() ? source.files[number].string() : "?";
      mapped += fmt::format("{}:{}:{}: {}\n", file, match[2].str(), match[3].str(), match[4].str());
    } else if (!line.empty()) {
      mapped += line + '\n';
    }
  }
  return mapped;
}

// The info log of a shader or program object whose `status` (GL_COMPILE_STATUS or
// GL_LINK_STATUS) is not GL_TRUE, or nothing if it is. The getters are the object kind's pair:
// glGetShaderiv and glGetShaderInfoLog, or glGetProgramiv and glGetProgramInfoLog.
template <typename GetParameter, typename GetInfoLog>
std::optional<std::string> failureLog(GLuint object, GLenum status, GetParameter getParameter,
                                      GetInfoLog getInfoLog) {
  GLint ok = GL_FALSE;
  getParameter(object, status, &ok);
  if (ok == GL_TRUE) return std::nullopt;
  GLint length = 0;
  getParameter(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  getInfoLog(object, length, nullptr, log.data());
  return std::string(log.c_str());  // up to the terminating NUL
}

GLuint compile(GLenum stage, const std::filesystem::path& path, const std::vector<std::string>& defines) {
  ExpandedSource source;
  expandInto(source, path, 0, defines);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  if (const auto log = failureLog(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog)) {
    glDeleteShader(shader);
    throw RenderError(fmt::format("shader compilation failed:\n{}", mapLog(*log, source)));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& directory, const std::string& vertexFile,
                             const std::string& fragmentFile, const std::vector<std::string>& defines) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, directory / vertexFile, defines);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, directory / fragmentFile, defines);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  if (const auto log = failureLog(program_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog)) {
    glDeleteProgram(program_);
    throw RenderError(fmt::format("shader program {} + {} in {} failed to link:\n{}", vertexFile, fragmentFile,
                                  directory.string(), *log));
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

void ShaderProgram::set(const char* name, float value) const { glUniform1f(glGetUniformLocation(program_, name), value); }
void ShaderProgram::set(const char* name, int value) const { glUniform1i(glGetUniformLocation(program_, name), value); }
void ShaderProgram::set(const char* name, const Eigen::Vector2f& value) const {
  glUniform2fv(glGetUniformLocation(program_, name), 1, value.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& value) const {
  glUniform3fv(glGetUniformLocation(program_, name), 1, value.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& value) const {
  glUniform4fv(glGetUniformLocation(program_, name), 1, value.data());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& value) const {
  // Eigen stores column-major, as GL expects.
  glUniformMatrix4fv(glGetUniformLocation(program_, name), 1, GL_FALSE, value.data());
}

}  // namespace buoysim
