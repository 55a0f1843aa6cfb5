// Typed, checked access to generator parameters.
#include "engine/scene/param_set.h"

#include <cmath>

#include <fmt/format.h>

namespace nusselt::scene {
namespace {
std::string_view type_name(const ParamValue& v) {
  switch (v.index()) {
    case 0: return "a boolean";
    case 1: return "a number";
    case 2: return "an array of 3 numbers";
    default: return "a string";
  }
}
}  // namespace

ParamSet::ParamSet(std::initializer_list<std::pair<std::string, ParamValue>> values) {
  for (const auto& [k, v] : values) set(k, v);
}

void ParamSet::set(const std::string& key, ParamValue value) {
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (values_[i].first == key) {
      values_[i].second = std::move(value);
      return;
    }
  values_.emplace_back(key, std::move(value));
  used_.push_back(false);
}

const ParamValue* ParamSet::find(std::string_view key) const {
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (values_[i].first == key) {
      used_[i] = true;
      return &values_[i].second;
    }
  return nullptr;
}

bool ParamSet::boolean(std::string_view key, bool fallback) const {
  const ParamValue* v = find(key);
  if (!v) return fallback;
  if (const bool* b = std::get_if<bool>(v)) return *b;
  throw ParamError(std::string(key), fmt::format("expected a boolean, got {}", type_name(*v)));
}

double ParamSet::number(std::string_view key, double fallback, double min, double max) const {
  const ParamValue* v = find(key);
  if (!v) return fallback;
  const double* d = std::get_if<double>(v);
  if (!d) throw ParamError(std::string(key), fmt::format("expected a number, got {}", type_name(*v)));
  if (!std::isfinite(*d) || *d < min || *d > max)
    throw ParamError(std::string(key), fmt::format("expected a number in [{}, {}], got {}", min, max, *d));
  return *d;
}

int ParamSet::integer(std::string_view key, int fallback, int min, int max) const {
  const ParamValue* v = find(key);
  if (!v) return fallback;
  const double* d = std::get_if<double>(v);
  if (!d || !std::isfinite(*d) || std::floor(*d) != *d || *d < min || *d > max)
    throw ParamError(std::string(key), fmt::format("expected a whole number in [{}, {}], got {}", min, max,
                                                   d ? fmt::format("{}", *d) : std::string(type_name(*v))));
  return static_cast<int>(*d);
}

glm::vec3 ParamSet::vec3(std::string_view key, const glm::vec3& fallback) const {
  const ParamValue* v = find(key);
  if (!v) return fallback;
  const glm::vec3* p = std::get_if<glm::vec3>(v);
  if (!p || !std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->z))
    throw ParamError(std::string(key), fmt::format("expected an array of 3 finite numbers, got {}", type_name(*v)));
  return *p;
}

std::string ParamSet::string(std::string_view key, const std::string& fallback) const {
  const ParamValue* v = find(key);
  if (!v) return fallback;
  if (const std::string* s = std::get_if<std::string>(v)) return *s;
  throw ParamError(std::string(key), fmt::format("expected a string, got {}", type_name(*v)));
}

void ParamSet::reject_unused(std::string_view owner) const {
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (!used_[i]) throw ParamError(values_[i].first, fmt::format("{} has no parameter '{}'", owner, values_[i].first));
}

}  // namespace nusselt::scene
