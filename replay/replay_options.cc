#include "replay/replay_options.h"

#include <cmath>
#include <sstream>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {

bool ReplayOptions::IsValid(std::string* why) const {
  std::ostringstream voxel;
  voxel << map_voxel_size_m;
  return Require(map_voxel_size_m > 0.0 && std::isfinite(map_voxel_size_m),
                 "map_voxel_size_m must be a positive finite number, got " + voxel.str(), why) &&
         Require(zeroing_frames >= 1,
                 "zeroing_frames must be at least 1, got " + std::to_string(zeroing_frames), why) &&
         RequirePositive(exec_reply_timeout_s, "exec_reply_timeout_s", why) &&
         Require(estimator_parameters.is_object(),
                 "estimator_parameters must be a JSON object, got " + estimator_parameters.dump(),
                 why);
}

}  // namespace wb
