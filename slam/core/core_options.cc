#include "slam/core/core_options.h"

#include "common/fields.h"

namespace wb {

bool CoreOptions::IsValid(std::string* why) const {
  return FieldsAreFinite(*this, why) && keyframer.IsValid(why) && scans.IsValid(why) &&
         loop_candidates.IsValid(why) && verification.IsValid(why) && pose_graph.IsValid(why) &&
         merging.IsValid(why) && place_gate.IsValid(why) && heading_drift.IsValid(why) && scale.IsValid(why);
}

}  // namespace wb
