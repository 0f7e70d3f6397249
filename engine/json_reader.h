#pragma once
// Typed, checked access to JSON documents from asset files. Every failed check throws an
// AssetError naming the file, the dotted path of the field and what was expected, so a user
// who wrote a bad file gets one line that tells them where to look.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "engine/asset_error.h"

namespace fg {

/// A view of one JSON value inside a file, remembering its path for error messages.
class JsonReader {
 public:
  /// Wraps a value; `file` and `path` are used only to phrase errors.
  JsonReader(const nlohmann::json& value, std::string file, std::string path = "");

  /// Parses a whole file; throws AssetError on a missing file or a syntax error (with position).
  static nlohmann::json parse_file(const std::string& file);

  /// The member `key` of this object; throws if this is not an object or the key is missing.
  JsonReader at(const std::string& key) const;
  /// True when this is an object that has `key`.
  bool has(const std::string& key) const;
  /// Element `i` of this array.
  JsonReader at(size_t i) const;
  /// Number of elements; throws unless this is an array.
  size_t array_size() const;
  /// Number of elements; throws unless this is an array of exactly `n`.
  void expect_array_size(size_t n) const;

  /// A finite number; throws on a non-number, NaN or infinity.
  double number() const;
  /// A finite number in [lo, hi].
  double number_in(double lo, double hi) const;
  /// A finite number > 0.
  double positive() const;
  /// An integer in [lo, hi].
  long integer_in(long lo, long hi) const;
  /// A boolean.
  bool boolean() const;
  /// A string.
  std::string string() const;
  /// A string of exactly 16 hexadecimal digits (a hash as the program writes it), as a number.
  uint64_t hex64() const;
  /// An array of exactly N finite numbers.
  template <size_t N>
  std::array<double, N> numbers() const {
    expect_array_size(N);
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = at(i).number();
    return out;
  }
  /// An array of exactly 3 finite numbers.
  Eigen::Vector3d vector3() const {
    const auto a = numbers<3>();
    return Eigen::Vector3d(a[0], a[1], a[2]);
  }
  /// An array of exactly 3 finite numbers, each in [lo, hi].
  Eigen::Vector3d vector3_in(double lo, double hi) const;
  /// An array of finite numbers of any length.
  std::vector<double> number_list() const;

  /// Throws an AssetError about this field with the given expectation.
  [[noreturn]] void fail(const std::string& expected) const;

  /// Dotted path of this value ("fingers[2].joints[0].stiffness").
  const std::string& path() const { return path_; }
  /// The file this value came from.
  const std::string& file() const { return file_; }
  /// The raw JSON value.
  const nlohmann::json& raw() const { return *value_; }

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace fg
