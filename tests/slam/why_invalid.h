#pragma once

// What IsValid says of options it refuses ("valid" for options it accepts), so
// a rule's test states the exact text in one line.

#include <string>

namespace wb {

template <typename Options>
std::string WhyInvalid(const Options& options) {
  std::string why;
  return options.IsValid(&why) ? "valid" : why;
}

}  // namespace wb
