#include "engine/json_reader.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace fg {

JsonReader::JsonReader(const nlohmann::json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

nlohmann::json JsonReader::parse_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw AssetError(file, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return nlohmann::json::parse(buffer.str());
  } catch (const nlohmann::json::exception& e) {
    // Syntax errors and numbers too large for a double; nlohmann's message carries the
    // position ("at line 3, column 5") after a "[json.exception.<kind>] " prefix we drop.
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    throw AssetError(file, "", "invalid JSON: " + what);
  }
}

void JsonReader::fail(const std::string& expected) const {
  throw AssetError(file_, path_.empty() ? "(top level)" : path_, expected);
}

JsonReader JsonReader::at(const std::string& key) const {
  if (!value_->is_object()) fail("expected an object");
  auto it = value_->find(key);
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (it == value_->end()) throw AssetError(file_, child, "missing required field");
  return JsonReader(*it, file_, child);
}

bool JsonReader::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::at(size_t i) const {
  if (!value_->is_array()) fail("expected an array");
  if (i >= value_->size()) fail("expected at least " + std::to_string(i + 1) + " elements");
  return JsonReader((*value_)[i], file_, path_ + "[" + std::to_string(i) + "]");
}

size_t JsonReader::array_size() const {
  if (!value_->is_array()) fail("expected an array");
  return value_->size();
}

void JsonReader::expect_array_size(size_t n) const {
  if (!value_->is_array() || value_->size() != n) {
    std::string got = value_->is_array() ? std::to_string(value_->size()) + " elements"
                                         : std::string("a ") + value_->type_name();
    fail("expected an array of " + std::to_string(n) + " numbers, got " + got);
  }
}

double JsonReader::number() const {
  // nlohmann parses "NaN" as invalid JSON, but a NaN can still arrive as a string or null.
  if (!value_->is_number()) fail(std::string("expected a number, got ") + value_->type_name());
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonReader::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "expected a number in [" << lo << ", " << hi << "], got " << v;
    fail(os.str());
  }
  return v;
}

double JsonReader::positive() const {
  const double v = number();
  if (!(v > 0)) {
    std::ostringstream os;
    os << "expected a positive number, got " << v;
    fail(os.str());
  }
  return v;
}

long JsonReader::integer_in(long lo, long hi) const {
  if (!value_->is_number_integer()) fail("expected an integer");
  // nlohmann keeps integers above LONG_MAX unsigned; get<long> would wrap them to negatives.
  const bool huge =
      value_->is_number_unsigned() &&
      value_->get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<long>::max());
  const long v = huge ? 0 : value_->get<long>();
  if (huge || v < lo || v > hi) {
    fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
         (huge ? std::to_string(value_->get<uint64_t>()) : std::to_string(v)));
  }
  return v;
}

Eigen::Vector3d JsonReader::vector3_in(double lo, double hi) const {
  expect_array_size(3);
  return Eigen::Vector3d(at(0).number_in(lo, hi), at(1).number_in(lo, hi), at(2).number_in(lo, hi));
}

bool JsonReader::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false");
  return value_->get<bool>();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) fail("expected a string");
  return value_->get<std::string>();
}

uint64_t JsonReader::hex64() const {
  const std::string s = string();
  if (s.size() != 16 || s.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    fail("expected 16 hexadecimal digits");
  return std::stoull(s, nullptr, 16);
}

std::vector<double> JsonReader::number_list() const {
  const size_t n = array_size();
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = at(i).number();
  return out;
}

}  // namespace fg
