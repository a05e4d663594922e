#pragma once

// A number as the rules of an options struct's IsValid show it ("got -0.5"):
// six significant digits, nan and inf as such.

#include <sstream>
#include <string>

namespace wb {

inline std::string NumberText(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace wb
