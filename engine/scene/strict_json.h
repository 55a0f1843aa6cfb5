// The strict JSON reader under the scene file reader (scene_json.cpp): a JSON value located by its
// RFC 6901 pointer, and an object reader whose every failure names the file, the pointer and what
// was expected, and which rejects the fields nobody asked for. Its JSON is nlohmann's ordered
// kind, so that what is read and written back keeps its order.
#pragma once
#include <cmath>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "engine/scene/scene_error.h"

namespace nusselt::scene::strict_json {

using json = nlohmann::ordered_json;

// The RFC 6901 form of one key: '~' as "~0", '/' as "~1".
std::string escape_pointer_token(std::string_view token);
// "a string", "an array", ... for messages.
std::string_view type_of(const json& j);

// A JSON value with its pointer, for messages.
struct Located {
  const json& value;
  std::string pointer;
  const std::string& file;

  [[noreturn]] void fail(std::string_view message) const {
    throw SceneError(fmt::format("{}: {}: {}", file, pointer.empty() ? "/" : pointer, message));
  }
  Located at(std::size_t index) const { return {value[index], pointer + "/" + std::to_string(index), file}; }
};

// Reads the fields of one JSON object; finish() rejects the fields nobody asked for.
class ObjectReader {
 public:
  explicit ObjectReader(Located where) : where_(where) {
    if (!where_.value.is_object()) where_.fail(fmt::format("expected an object, got {}", type_of(where_.value)));
  }

  bool has(const std::string& key) const { return where_.value.contains(key); }
  // The field, which must exist.
  Located field(const std::string& key) {
    seen_.insert(key);
    if (!has(key)) where_.fail(fmt::format("missing field '{}'", key));
    return {where_.value.at(key), where_.pointer + "/" + escape_pointer_token(key), where_.file};
  }

  std::string string(const std::string& key) { return as_string(field(key)); }
  std::string string(const std::string& key, const std::string& fallback) { return has(key) ? string(key) : fallback; }
  double number(const std::string& key, double min, double max) { return as_number(field(key), min, max); }
  double number(const std::string& key, double fallback, double min, double max) {
    return has(key) ? number(key, min, max) : fallback;
  }
  // A whole number in [min, max].
  int integer(const std::string& key, int fallback, int min, int max) {
    if (!has(key)) return fallback;
    Located f = field(key);
    const double d = as_number(f, min, max);
    if (std::floor(d) != d) f.fail(fmt::format("expected a whole number, got {}", d));
    return static_cast<int>(d);
  }
  glm::vec3 vec3(const std::string& key, const glm::vec3& fallback) { return has(key) ? as_vec3(field(key)) : fallback; }
  glm::vec3 direction(const std::string& key, const glm::vec3& fallback) {
    if (!has(key)) return fallback;
    Located f = field(key);
    glm::vec3 d = as_vec3(f);
    const float length = glm::length(d);
    if (!(length > 1e-12f)) f.fail("expected a non-zero direction");
    // Normalize only what is not unit already, so that written directions read back bit for bit.
    return std::abs(length - 1.0f) > 1e-6f ? d / length : d;
  }
  // An array field (absent: empty).
  std::vector<Located> array(const std::string& key) {
    std::vector<Located> out;
    if (!has(key)) return out;
    Located f = field(key);
    if (!f.value.is_array()) f.fail(fmt::format("expected an array, got {}", type_of(f.value)));
    for (std::size_t i = 0; i < f.value.size(); ++i) out.push_back(f.at(i));
    return out;
  }
  void finish() const {
    for (auto it = where_.value.begin(); it != where_.value.end(); ++it)
      if (!seen_.count(it.key()))
        Located{it.value(), where_.pointer + "/" + escape_pointer_token(it.key()), where_.file}.fail(
            fmt::format("unknown field '{}'", it.key()));
  }
  const Located& where() const { return where_; }

  static std::string as_string(const Located& f) {
    if (!f.value.is_string()) f.fail(fmt::format("expected a string, got {}", type_of(f.value)));
    return f.value.get<std::string>();
  }
  static double as_number(const Located& f, double min, double max) {
    if (!f.value.is_number()) f.fail(fmt::format("expected a number, got {}", type_of(f.value)));
    const double d = f.value.get<double>();
    if (!std::isfinite(d) || d < min || d > max) f.fail(fmt::format("expected a number in [{}, {}], got {}", min, max, d));
    return d;
  }
  static glm::vec3 as_vec3(const Located& f) {
    if (!f.value.is_array() || f.value.size() != 3) f.fail(fmt::format("expected an array of 3 numbers, got {}", type_of(f.value)));
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
      const double d = as_number(f.at(i), -3.4e38, 3.4e38);
      v[i] = float(d);
    }
    return v;
  }

 private:
  Located where_;
  std::set<std::string> seen_;
};

}  // namespace nusselt::scene::strict_json
