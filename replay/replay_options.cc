#include "replay/replay_options.h"

#include <cmath>
#include <sstream>

#include "common/fields.h"

namespace wb {

bool ReplayOptions::IsValid(std::string* why) const {
  std::ostringstream voxel;
  voxel << map_voxel_size_m;
  return Require(map_voxel_size_m > 0.0 && std::isfinite(map_voxel_size_m),
                 "map_voxel_size_m must be a positive finite number, got " + voxel.str(), why) &&
         Require(zeroing_frames >= 1,
                 "zeroing_frames must be at least 1, got " + std::to_string(zeroing_frames), why) &&
         Require(estimator_parameters.is_object(),
                 "estimator_parameters must be a JSON object, got " + estimator_parameters.dump(),
                 why);
}

}  // namespace wb
