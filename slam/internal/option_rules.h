#pragma once

// The rules an IsValid(std::string* why) of slam/ writes most: each names the
// field and what it expects, and shows the value ("keyframe_distance_m must be
// positive, got -1"). A NaN fails every one of them. The text is made only
// when a rule fails: ICP checks its options on every alignment.

#include <sstream>
#include <string>

#include "common/fields.h"

namespace wb {
namespace internal {

// The value as an error text shows it: shortest form, six significant digits.
template <typename T>
std::string Shown(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

inline bool RequirePositive(double value, const char* name, std::string* why) {
  return value > 0.0 || Require(false, std::string(name) + " must be positive, got " + Shown(value), why);
}

inline bool RequireNotNegative(double value, const char* name, std::string* why) {
  return value >= 0.0 || Require(false, std::string(name) + " must not be negative, got " + Shown(value), why);
}

inline bool RequireAtLeast(int value, int minimum, const char* name, std::string* why) {
  return value >= minimum ||
         Require(false, std::string(name) + " must be at least " + Shown(minimum) + ", got " + Shown(value), why);
}

// 0 <= value <= 1.
inline bool RequireFraction(double value, const char* name, std::string* why) {
  return (value >= 0.0 && value <= 1.0) ||
         Require(false, std::string(name) + " must be between 0 and 1, got " + Shown(value), why);
}

// A part's rules within a composed struct, its field names with the prefix its
// Visit nests them under (as the JSON names them).
template <typename Part>
bool PartIsValid(const Part& part, const std::string& prefix, std::string* why) {
  std::string part_why;
  if (part.IsValid(&part_why)) return true;
  return Require(false, prefix + part_why, why);
}

}  // namespace internal
}  // namespace wb
