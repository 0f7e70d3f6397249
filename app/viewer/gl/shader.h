#pragma once
// A GLSL program built from a vertex and a fragment shader file, with cached uniform lookups.

#include <string>
#include <unordered_map>

#include <Eigen/Core>

namespace fg::viewer {

/// Compiled and linked vertex + fragment program (needs a current GL context).
class ShaderProgram {
 public:
  ShaderProgram() = default;
  /// Compiles `dir`/`name`.vert and .frag with `defines` ("#define ..." lines) inserted after
  /// their #version line; throws std::runtime_error with the file and the GL log.
  ShaderProgram(const std::string& dir, const std::string& name, const std::string& defines = "");
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  /// Makes the program current.
  void use() const;
  /// Uniform setters (silently ignore uniforms the compiler optimised away).
  void set(const char* name, int v);
  void set(const char* name, float v);
  void set(const char* name, const Eigen::Vector3f& v);
  void set(const char* name, const Eigen::Vector4f& v);
  void set(const char* name, const Eigen::Matrix3f& m);
  void set(const char* name, const Eigen::Matrix4f& m);

 private:
  int location(const char* name);
  unsigned program_ = 0;
  std::unordered_map<std::string, int> locations_;
};

}  // namespace fg::viewer
