#pragma once

// The study's recordings: each (track, loops, seed) is simulated once into
// <dir>/<DatasetFileName(key)> and reused by every later study while its
// recorded simulation parameters and program version match (the thesis
// protocol: record once, replay for every configuration).

#include <map>
#include <string>
#include <vector>

#include "study/dataset_key.h"

namespace wb {

struct DatasetCacheOptions {
  std::string dir;          // no default: the study command puts it beside the study's phases
  int jobs = 1;             // simulations in parallel, one child process each
  bool resimulate = false;  // ignore recordings already there
  bool quiet = false;       // no line per dataset on stderr

  bool IsValid(std::string* why) const;
};

// Returns the path of every key's dataset, simulating the missing or stale
// ones. Throws std::invalid_argument for options that are not valid and
// std::runtime_error naming the dataset when a simulation fails.
std::map<DatasetKey, std::string> EnsureDatasets(const std::vector<DatasetKey>& keys,
                                                 const DatasetCacheOptions& options);

}  // namespace wb
