#pragma once

// What the rules of options structs (their IsValid, written with Require of
// common/fields.h) and the entry points that check them share.

#include <sstream>
#include <stdexcept>
#include <string>

namespace wb {

// A number as a rule's message shows it ("got -0.5"): six significant digits,
// nan and inf as such.
inline std::string NumberText(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// The rule of a composed struct that its part `name` is valid: false, with the
// part's rule named by the part in *why ("mast: radius_m must be positive, got 0").
template <class Part>
bool RequirePart(const Part& part, const std::string& name, std::string* why) {
  std::string part_why;
  if (part.IsValid(&part_why)) return true;
  if (why != nullptr) *why = name + ": " + part_why;
  return false;
}

// Throws std::invalid_argument("<what>: <the rule broken>") unless options.IsValid.
template <class Options>
void ThrowUnlessValid(const std::string& what, const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(what + ": " + why);
}

}  // namespace wb
