#pragma once

// `whiskerbench export`: a dataset through the replay's sensor front end
// (sensor_front_end.h) with one whisker configuration, written as what the
// replay's estimators see, for an existing ROS 2 SLAM to consume: per frame
// the enabled whiskers' contact tips as sensor_msgs/msg/PointCloud2 in
// base_link, with the robot's own /odom and /tf (io/contacts_writer.h;
// docs/dataset.md, "Export for ROS 2 SLAM").

#include <cstdint>
#include <functional>
#include <string>

#include "io/mcap_writer.h"
#include "replay/replay_options.h"

namespace wb {

struct ContactExportOptions {
  // N1..N8, S1..S8 or custom:<list>, as `replay --config` takes it; the
  // replay's default. The rest of the front end (zeroing, inverse model, fault
  // detection, no injected faults) is the replay's default too, so the
  // contacts are those a default replay's estimator gets.
  std::string configuration = ReplayOptions().configuration;
  // MCAP chunk compression, "zstd", "lz4" or "" (none): the dataset writer's
  // default (McapWriterOptions), which every MCAP reader decodes.
  std::string compression = McapWriterOptions().compression;

  // The MCAP writer's options of an export: these, library "whiskerbench <version>".
  McapWriterOptions McapOptions() const;
  // The configuration is checked where it is parsed (ParseWhiskerConfiguration).
  bool IsValid(std::string* why) const;
};

// What an export wrote.
struct ContactExportSummary {
  std::string dataset_sha256;
  int enabled_whiskers = 0;
  uint64_t frames = 0;  // messages on each of /whiskers/contacts, /odom and /tf: every frame of the dataset
  uint64_t frames_with_contacts = 0;  // clouds with at least one point
  uint64_t contacts = 0;  // points over all clouds
};

// Writes the export of `dataset_path` to `output_path` (as
// `<output_path>.partial-<pid>`, renamed when complete; `on_progress` gets the
// fraction of the track done). Nothing is left under either name when it
// throws: std::invalid_argument("export: <why>") for options that are not
// valid, or for an output that is the dataset itself; std::invalid_argument
// for an unknown configuration; std::runtime_error for an output that cannot
// be created (before any work), a file that is not a dataset, or a dataset
// shorter than the front end's zeroing frames.
ContactExportSummary ExportContacts(const std::string& dataset_path, const ContactExportOptions& options,
                                    const std::string& output_path,
                                    const std::function<void(double)>& on_progress = {});

}  // namespace wb
