#include "io/dataset_reader.h"

#include <stdexcept>
#include <string>

#include "io/internal/dataset_header.h"
#include "io/internal/dataset_reading.h"
#include "io/internal/frame_assembler.h"

namespace wb {
namespace {

using internal::kNumTopics;
using internal::kTopics;
using internal::TopicSpec;

[[noreturn]] void FailFile(const std::string& path, const std::string& what,
                           const std::string& expected) {
  throw std::runtime_error("DatasetReader: '" + path + "': " + what + ": expected " + expected);
}

}  // namespace

DatasetReader::DatasetReader(const std::string& path) : mcap_(path) {
  // The metadata first: without it this is not a whiskerbench dataset at all.
  const McapMetadata* record = nullptr;
  for (const McapMetadata& m : mcap_.metadata()) {
    if (m.name != "whiskerbench") continue;
    if (record != nullptr) FailFile(path, "several 'whiskerbench' metadata records", "exactly one");
    record = &m;
  }
  if (record == nullptr) {
    FailFile(path, "no 'whiskerbench' metadata record",
             "a whiskerbench dataset written by DatasetWriter (docs/dataset.md)");
  }
  if (mcap_.header().profile != "ros2")
    FailFile(path, "MCAP profile is \"" + mcap_.header().profile + "\"", "\"ros2\"");
  header_ = internal::ParseDatasetHeader(path, record->entries);

  for (int t = 0; t < kNumTopics; ++t) {
    const TopicSpec& spec = kTopics[t];
    const McapChannel* channel = nullptr;
    for (const auto& [id, c] : mcap_.channels()) {
      if (c.topic != spec.name) continue;
      if (channel != nullptr)
        FailFile(path, std::string("several channels on topic ") + spec.name, "one per topic");
      channel = &c;
    }
    const std::string expected_type =
        "a channel with schema " + std::string(spec.type) + " (ros2msg) and cdr messages";
    if (channel == nullptr)
      FailFile(path, std::string("no channel on topic ") + spec.name, expected_type);
    const auto schema = mcap_.schemas().find(channel->schema_id);
    if (schema == mcap_.schemas().end() || schema->second.name != spec.type ||
        schema->second.encoding != "ros2msg" || channel->message_encoding != "cdr") {
      FailFile(path,
               std::string("topic ") + spec.name + " has schema \"" +
                   (schema == mcap_.schemas().end() ? "" : schema->second.name) +
                   "\" and message encoding \"" + channel->message_encoding + "\"",
               expected_type);
    }
    topic_of_channel_[channel->id] = t;
  }
}

uint64_t DatasetReader::ForEachFrame(const std::function<void(const SimFrame&)>& on_frame) const {
  return internal::AssembleFrames(mcap_, header_, topic_of_channel_, on_frame);
}

}  // namespace wb
