#pragma once

// The fields of an options struct, declared once. A struct lists its fields in
// one member template, with a line of documentation each:
//
//   struct KeyframerOptions {
//     double distance_m = 0.25;  // why this default (its source)
//     template <class Visitor> void Visit(Visitor& v) {
//       v(WB_FIELD(distance_m, "travelled odometry distance per node"));
//     }
//     bool IsValid(std::string* why) const;
//   };
//
// and every use of the fields by name runs over that list (in the spirit of
// Drake's Serialize(Archive*) with DRAKE_NVP): overrides from JSON
// (ApplyJsonFields: an unknown key or a wrong type throws), the JSON of the
// values in effect (FieldsToJson), a listing (ListFields) and the check that
// every number is finite (FieldsAreFinite). A composed struct visits its parts
// with v.Nest("prefix_", part), which names the part's fields with the prefix.
// The rules of IsValid(std::string* why) (as ceres::Solver::Options::IsValid)
// are written with Require, which names the field and what is expected.

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace wb {

template <typename T>
struct Field {
  std::string_view name;
  T* value;
  std::string_view doc;
};

#define WB_FIELD(member, doc) ::wb::Field<std::remove_reference_t<decltype(member)>>{#member, &(member), doc}

// False, with `message` in *why (when why is not null), unless `ok`.
inline bool Require(bool ok, const std::string& message, std::string* why) {
  if (!ok && why != nullptr) *why = message;
  return ok;
}

namespace internal {

// Carries the name prefix of nested parts; every visitor derives from it.
template <typename Derived>
class PrefixedVisitor {
 public:
  template <typename Part>
  void Nest(std::string_view prefix, Part& part) {
    const size_t kept = prefix_.size();
    prefix_ += prefix;
    part.Visit(static_cast<Derived&>(*this));
    prefix_.resize(kept);
  }

 protected:
  std::string Name(std::string_view name) const { return prefix_ + std::string(name); }

 private:
  std::string prefix_;
};

class JsonWriter : public PrefixedVisitor<JsonWriter> {
 public:
  template <typename T>
  void operator()(const Field<T>& f) {
    json[Name(f.name)] = *f.value;
  }
  nlohmann::json json = nlohmann::json::object();
};

class NameCollector : public PrefixedVisitor<NameCollector> {
 public:
  template <typename T>
  void operator()(const Field<T>& f) {
    names.insert(Name(f.name));
  }
  std::set<std::string> names;
};

class JsonReader : public PrefixedVisitor<JsonReader> {
 public:
  JsonReader(const nlohmann::json& overrides, std::string owner) : overrides_(overrides), owner_(std::move(owner)) {}

  template <typename T>
  void operator()(const Field<T>& f) {
    const std::string name = Name(f.name);
    const auto it = overrides_.find(name);
    if (it == overrides_.end()) return;
    const std::string where = owner_ + ", parameter '" + name + "': ";
    if constexpr (std::is_same_v<T, bool>) {
      if (!it->is_boolean()) throw std::invalid_argument(where + "expected true or false, got " + it->dump());
    } else if constexpr (std::is_integral_v<T>) {
      if (!it->is_number_integer()) throw std::invalid_argument(where + "expected an integer, got " + it->dump());
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!it->is_number()) throw std::invalid_argument(where + "expected a number, got " + it->dump());
    } else {
      static_assert(std::is_same_v<T, std::string>, "fields are bool, integers, floating point or strings");
      if (!it->is_string()) throw std::invalid_argument(where + "expected a string, got " + it->dump());
    }
    *f.value = it->template get<T>();
  }

 private:
  const nlohmann::json& overrides_;
  std::string owner_;
};

class FiniteChecker : public PrefixedVisitor<FiniteChecker> {
 public:
  template <typename T>
  void operator()(const Field<T>& f) {
    if constexpr (std::is_floating_point_v<T>) {
      if (first_bad.empty() && !std::isfinite(*f.value)) first_bad = Name(f.name);
    }
  }
  std::string first_bad;
};

}  // namespace internal

// One field as ListFields describes it.
struct FieldDescription {
  std::string name;
  std::string type;  // "number", "integer", "bool" or "string"
  nlohmann::json value;
  std::string doc;
};

namespace internal {

class Lister : public PrefixedVisitor<Lister> {
 public:
  template <typename T>
  void operator()(const Field<T>& f) {
    const char* type = std::is_same_v<T, bool>         ? "bool"
                       : std::is_integral_v<T>         ? "integer"
                       : std::is_floating_point_v<T>   ? "number"
                                                       : "string";
    fields.push_back({Name(f.name), type, *f.value, std::string(f.doc)});
  }
  std::vector<FieldDescription> fields;
};

}  // namespace internal

// The JSON object of every field's value, by name.
template <typename Options>
nlohmann::json FieldsToJson(Options options) {
  internal::JsonWriter writer;
  options.Visit(writer);
  return writer.json;
}

// Sets the fields named in `overrides` (a JSON object). Throws
// std::invalid_argument naming `owner` (e.g. "estimator 'core'") for a value
// that is not an object, a key that names no field, or a value of the wrong type.
template <typename Options>
void ApplyJsonFields(const nlohmann::json& overrides, const std::string& owner, Options* options) {
  if (!overrides.is_object()) throw std::invalid_argument(owner + ": parameters must be a JSON object");
  internal::NameCollector names;
  options->Visit(names);
  for (const auto& item : overrides.items()) {
    if (names.names.count(item.key()) == 0) {
      throw std::invalid_argument(owner + " has no parameter '" + item.key() + "'");
    }
  }
  internal::JsonReader reader(overrides, owner);
  options->Visit(reader);
}

template <typename Options>
std::vector<FieldDescription> ListFields(Options options) {
  internal::Lister lister;
  options.Visit(lister);
  return lister.fields;
}

// False, naming the first field that is NaN or infinite in *why, if any is.
template <typename Options>
bool FieldsAreFinite(Options options, std::string* why) {
  internal::FiniteChecker checker;
  options.Visit(checker);
  return Require(checker.first_bad.empty(), checker.first_bad + " must be a finite number", why);
}

}  // namespace wb
