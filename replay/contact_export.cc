#include "replay/contact_export.h"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

#include "common/file_util.h"
#include "common/option_rules.h"
#include "io/contacts_writer.h"
#include "io/dataset_reader.h"
#include "replay/dataset_parameters.h"
#include "replay/sensor_front_end.h"
#include "robot_model/tracks.h"
#include "robot_model/whisker_configurations.h"
#include "whiskerbench/version.h"

namespace wb {
namespace {

// The mounts of the enabled whiskers, for /tf_static.
std::map<int, Eigen::Isometry3d> EnabledMounts(const DatasetHeader& header, const WhiskerMask& mask) {
  std::map<int, Eigen::Isometry3d> mounts;
  for (int w : EnabledWhiskers(mask)) mounts.emplace(w, header.mounts[static_cast<size_t>(w)].T_robot_whisker);
  return mounts;
}

// The "whiskerbench_export" metadata: where the contacts come from.
std::map<std::string, std::string> ExportMetadata(const std::string& dataset_sha256, const std::string& configuration,
                                                  const WhiskerMask& mask) {
  std::string whiskers;
  for (int w : EnabledWhiskers(mask)) whiskers += (whiskers.empty() ? "" : ",") + std::to_string(w);
  return {{"dataset_sha256", dataset_sha256}, {"configuration", configuration}, {"whiskers", whiskers}};
}

std::vector<WhiskerContact> ContactsOf(const EstimatorFrame& input) {
  std::vector<WhiskerContact> contacts;
  contacts.reserve(input.contacts.size());
  for (const TipObservation& tip : input.contacts) contacts.push_back({tip.whisker, tip.tip_robot_m});
  return contacts;
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code error;  // false when either does not exist
  return std::filesystem::equivalent(a, b, error);
}

// Every frame of the dataset through the front end into `writer`, counted in
// `summary`; returns the number of frames read.
uint64_t WriteFrames(const DatasetReader& reader, SensorFrontEnd& front_end, ContactsWriter& writer,
                     const std::function<void(double)>& on_progress, ContactExportSummary& summary) {
  const double duration_s = MakeTrack(TrackOptionsOfDataset(reader.header())).duration_s();
  const SensorFrontEnd::FrameCallback write = [&](const SimFrame& frame, const EstimatorFrame& input) {
    writer.Write(frame, ContactsOf(input));
    summary.frames += 1;
    summary.frames_with_contacts += !input.contacts.empty();
    summary.contacts += input.contacts.size();
    if (on_progress && frame.stamp_ns % 1'000'000'000 == 0) on_progress(frame.stamp_ns * 1e-9 / duration_s);
  };
  return reader.ForEachFrame([&](const SimFrame& recorded) { front_end.Add(recorded, write); });
}

}  // namespace

McapWriterOptions ContactExportOptions::McapOptions() const {
  McapWriterOptions mcap;
  mcap.library = std::string("whiskerbench ") + WHISKERBENCH_VERSION;
  mcap.compression = compression;
  return mcap;
}

bool ContactExportOptions::IsValid(std::string* why) const { return McapOptions().IsValid(why); }

ContactExportSummary ExportContacts(const std::string& dataset_path, const ContactExportOptions& options,
                                    const std::string& output_path, const std::function<void(double)>& on_progress) {
  ThrowUnlessValid("export", options);
  if (SameFile(dataset_path, output_path)) {
    throw std::invalid_argument("export: the output '" + output_path +
                                "' is the dataset itself; expected another path");
  }
  const ReplayOptions front_end_options;  // the replay's defaults (ContactExportOptions)
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  ContactExportSummary summary;
  summary.enabled_whiskers = static_cast<int>(mask.count());
  // The output is created first, so an unwritable path fails before any work;
  // a failure after removes it (WriteFileAtomically).
  WriteFileAtomically(output_path, [&](std::ostream& out) {
    const DatasetReader reader(dataset_path);
    summary.dataset_sha256 = Sha256OfFile(dataset_path);
    SensorFrontEnd front_end(reader.header(), mask, front_end_options);
    ContactsWriter writer(out, options.McapOptions(), EnabledMounts(reader.header(), mask),
                          ExportMetadata(summary.dataset_sha256, options.configuration, mask));
    const uint64_t frames = WriteFrames(reader, front_end, writer, on_progress, summary);
    // The front end holds the first frames back until it has zeroed the units on them.
    if (frames < static_cast<uint64_t>(front_end_options.zeroing_frames)) {
      throw std::runtime_error("export: dataset '" + dataset_path + "' has " + std::to_string(frames) +
                               " frames; the sensor front end needs at least " +
                               std::to_string(front_end_options.zeroing_frames) + " to zero the whiskers on");
    }
    writer.Finish();
  });
  if (on_progress) on_progress(1.0);
  return summary;
}

}  // namespace wb
