#pragma once

// Named access to the fields of an options struct: overrides from JSON by
// name (an unknown key or a wrong type throws) and the JSON of every value in
// effect, from one list so the two never disagree.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace wb {
namespace internal {

struct NamedParameter {
  std::string name;
  std::variant<double*, int*, bool*> value;
};

inline void ApplyOverrides(const std::string& estimator, const nlohmann::json& overrides,
                           const std::vector<NamedParameter>& parameters) {
  if (!overrides.is_object()) {
    throw std::invalid_argument("estimator '" + estimator + "': parameters must be a JSON object");
  }
  for (const auto& [key, value] : overrides.items()) {
    const NamedParameter* found = nullptr;
    for (const NamedParameter& p : parameters) {
      if (p.name == key) found = &p;
    }
    if (found == nullptr) {
      throw std::invalid_argument("estimator '" + estimator + "' has no parameter '" + key + "'");
    }
    const std::string where = "estimator '" + estimator + "', parameter '" + key + "': ";
    if (auto* d = std::get_if<double*>(&found->value)) {
      if (!value.is_number()) throw std::invalid_argument(where + "expected a number, got " + value.dump());
      **d = value.get<double>();
    } else if (auto* i = std::get_if<int*>(&found->value)) {
      if (!value.is_number_integer()) throw std::invalid_argument(where + "expected an integer, got " + value.dump());
      **i = value.get<int>();
    } else if (auto* b = std::get_if<bool*>(&found->value)) {
      if (!value.is_boolean()) throw std::invalid_argument(where + "expected true or false, got " + value.dump());
      **b = value.get<bool>();
    }
  }
}

inline nlohmann::json ParametersToJson(const std::vector<NamedParameter>& parameters) {
  nlohmann::json j = nlohmann::json::object();
  for (const NamedParameter& p : parameters) {
    std::visit([&](auto* v) { j[p.name] = *v; }, p.value);
  }
  return j;
}

}  // namespace internal
}  // namespace wb
