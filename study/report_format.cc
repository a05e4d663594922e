#include "study/report_format.h"

#include <cmath>
#include <sstream>

namespace wb {

std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string FixedOrDash(double value, int digits) { return std::isfinite(value) ? Fixed(value, digits) : "-"; }

std::string Pct(double value) { return (value >= 0 ? "+" : "") + Fixed(value, 1); }

std::string Significant(double value) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace wb
