// Named parameters of a procedural generator (as pbrt's ParameterDictionary): an ordered list of
// name -> value read through typed getters with defaults. A getter that meets the wrong type, a
// value out of range, or a parameter no getter asked for is a ParamError naming the parameter,
// so that a scene file's reader can point at the exact field.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/scene/scene_error.h"

namespace nusselt::scene {

class ParamError : public SceneError {
 public:
  ParamError(std::string key, const std::string& message) : SceneError(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }  // empty when no single parameter is to blame

 private:
  std::string key_;
};

using ParamValue = std::variant<bool, double, glm::vec3, std::string>;

class ParamSet {
 public:
  ParamSet() = default;
  ParamSet(std::initializer_list<std::pair<std::string, ParamValue>> values);

  // Adds or replaces a value (keeps first-insertion order, which writers preserve).
  void set(const std::string& key, ParamValue value);
  const std::vector<std::pair<std::string, ParamValue>>& values() const { return values_; }

  bool boolean(std::string_view key, bool fallback) const;
  double number(std::string_view key, double fallback, double min, double max) const;
  // A whole number in [min, max].
  int integer(std::string_view key, int fallback, int min, int max) const;
  glm::vec3 vec3(std::string_view key, const glm::vec3& fallback) const;
  std::string string(std::string_view key, const std::string& fallback) const;

  // Throws a ParamError for the first parameter that no getter has read. `owner` names what
  // takes the parameters ("generator 'quad'").
  void reject_unused(std::string_view owner) const;

 private:
  const ParamValue* find(std::string_view key) const;

  std::vector<std::pair<std::string, ParamValue>> values_;
  mutable std::vector<bool> used_;
};

}  // namespace nusselt::scene
