#include "app/viewer/gl/shader.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <epoxy/gl.h>

namespace fg::viewer {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read shader " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

unsigned compile(GLenum kind, const std::string& path, const std::string& defines) {
  std::string src = read_file(path);
  const size_t eol = src.find('\n');
  if (!defines.empty() && eol != std::string::npos) src.insert(eol + 1, defines);
  const char* text = src.c_str();
  const unsigned s = glCreateShader(kind);
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error("shader " + path + " does not compile: " + log);
  }
  return s;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& dir, const std::string& name,
                             const std::string& defines) {
  const std::string base = dir + "/" + name;
  const unsigned vs = compile(GL_VERTEX_SHADER, base + ".vert", defines);
  const unsigned fs = compile(GL_FRAGMENT_SHADER, base + ".frag", defines);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw std::runtime_error("shaders " + base + ".vert/.frag do not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

void ShaderProgram::use() const { glUseProgram(program_); }

int ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it == locations_.end())
    it = locations_.emplace(name, glGetUniformLocation(program_, name)).first;
  return it->second;
}

void ShaderProgram::set(const char* name, int v) { glUniform1i(location(name), v); }
void ShaderProgram::set(const char* name, float v) { glUniform1f(location(name), v); }
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) {
  glUniform3fv(location(name), 1, v.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) {
  glUniform4fv(location(name), 1, v.data());
}
// Eigen is column-major like GL, so no transpose.
void ShaderProgram::set(const char* name, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, m.data());
}

}  // namespace fg::viewer
