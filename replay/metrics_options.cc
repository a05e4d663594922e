// The rules of the metrics' options (metrics.h).

#include <cmath>
#include <sstream>
#include <string>

#include "common/fields.h"
#include "replay/metrics.h"

namespace wb {
namespace {

std::string Text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

bool AssociationOptions::IsValid(std::string* why) const {
  return Require(max_time_difference_s >= 0.0 && std::isfinite(max_time_difference_s),
                 "max_time_difference_s must be a finite number >= 0, got " + Text(max_time_difference_s),
                 why) &&
         Require(std::isfinite(estimate_time_offset_s),
                 "estimate_time_offset_s must be a finite number, got " + Text(estimate_time_offset_s), why);
}

bool ApeOptions::IsValid(std::string* why) const {
  return Require(!correct_scale || alignment != Alignment::kNone,
                 "correct_scale needs alignment kSe3 or kSe2 (evo's scale-only mode is not offered), "
                 "got alignment kNone",
                 why);
}

bool RpeOptions::IsValid(std::string* why) const {
  return Require(delta_frames >= 1, "delta_frames must be at least 1, got " + std::to_string(delta_frames), why);
}

}  // namespace wb
