#pragma once

// The rules an IsValid(std::string* why) writes most, and what the entry points
// that check them share. Each rule names the field and what it expects, and
// shows the value ("keyframe_distance_m must be positive, got -1"); a NaN fails
// every one. The text is made only when a rule fails, because some options are
// checked on every control step or alignment.

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "common/fields.h"

namespace wb {

// A number as a rule's message shows it ("got -0.5"): six significant digits,
// nan and inf as such; an int as an int.
template <typename T>
std::string NumberText(T value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

inline bool RequirePositive(double value, const char* name, std::string* why) {
  return value > 0.0 || Require(false, std::string(name) + " must be positive, got " + NumberText(value), why);
}

inline bool RequireNotNegative(double value, const char* name, std::string* why) {
  return value >= 0.0 || Require(false, std::string(name) + " must not be negative, got " + NumberText(value), why);
}

// A count or a size in pixels: shown whole however large.
template <typename Int, typename = std::enable_if_t<std::is_integral_v<Int>>>
bool RequireNotNegative(Int value, const char* name, std::string* why) {
  return value >= 0 || Require(false, std::string(name) + " must not be negative, got " + NumberText(value), why);
}

inline bool RequireAtLeast(int value, int minimum, const char* name, std::string* why) {
  return value >= minimum || Require(false, std::string(name) + " must be at least " + NumberText(minimum) +
                                                ", got " + NumberText(value),
                                            why);
}

// 0 <= value <= 1.
inline bool RequireFraction(double value, const char* name, std::string* why) {
  return (value >= 0.0 && value <= 1.0) ||
         Require(false, std::string(name) + " must be between 0 and 1, got " + NumberText(value), why);
}

// lo <= value <= hi, where `interval` is the range as the message writes it
// ("[1, 8192]", "(0, pi/2]"): a round bracket leaves that end out, so the
// check and its text cannot disagree.
template <typename T>
bool RequireIn(T value, T lo, T hi, const char* interval, const char* name, std::string* why) {
  const bool above_lo = interval[0] == '(' ? value > lo : value >= lo;
  const bool below_hi = interval[std::strlen(interval) - 1] == ')' ? value < hi : value <= hi;
  return (above_lo && below_hi) ||
         Require(false, std::string(name) + " must be in " + interval + ", got " + NumberText(value), why);
}

// The rules of a part of a composed struct: false, with the part's broken rule
// after `prefix` in *why ("mast: radius_m must be positive, got 0" with prefix
// "mast: ", or "scale_window_m ..." with prefix "scale_" where the part's Visit
// nests its fields under a name prefix).
template <class Part>
bool RequirePart(const Part& part, const std::string& prefix, std::string* why) {
  std::string part_why;
  if (part.IsValid(&part_why)) return true;
  return Require(false, prefix + part_why, why);
}

// Throws std::invalid_argument("<what>: <the rule broken>") unless options.IsValid.
template <class Options>
void ThrowUnlessValid(const std::string& what, const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(what + ": " + why);
}

}  // namespace wb
