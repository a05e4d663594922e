#pragma once

// What DatasetWriter and DatasetReader must agree on (docs/dataset.md).

#include <array>
#include <cstdio>
#include <string>

namespace wb::dataset_format {

// Version of the topic/metadata layout; bump on changes a replay must know about.
inline constexpr int kVersion = 1;

// Metadata keys the writer sets itself; DatasetInfo::metadata may not reuse them.
inline constexpr std::array<const char*, 8> kReservedMetadataKeys = {
    "format_version", "seed",    "track",       "loops",
    "sensor_rate_hz", "library", "hall_lsb_mT", "whisker_layout"};

// Frame id of whisker i on /tf_static.
inline std::string WhiskerFrameId(int whisker) {
  char name[16];
  std::snprintf(name, sizeof name, "whisker_%02d", whisker);
  return name;
}

}  // namespace wb::dataset_format
