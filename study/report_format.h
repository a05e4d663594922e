#pragma once

// How the studies' reports print numbers and lists.

#include <string>
#include <vector>

namespace wb {

// `digits` after the point, e.g. Fixed(0.12345, 3) = "0.123".
std::string Fixed(double value, int digits);
// As Fixed, or "-" for NaN or infinity (a value not measured).
std::string FixedOrDash(double value, int digits);
// A percentage with its sign and one digit, e.g. "+12.3", "-4.0".
std::string Pct(double value);
// Three significant digits, or "-" for NaN or infinity, e.g. "0.00123".
std::string Significant(double value);
// "a, b, c".
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace wb
