#pragma once

// The frames of a dataset's message stream, each checked before it is passed
// on (DatasetReader::ForEachFrame).

#include <cstdint>
#include <functional>
#include <map>

#include "io/dataset_reader.h"
#include "io/mcap_reader.h"

namespace wb::internal {

// Calls 'on_frame' for each frame of 'mcap' in time order and returns the
// number of frames; 'topic_of_channel' maps channel ids to the topic table
// (dataset_reading.h). Throws std::runtime_error "DatasetReader: '<file>':
// <what>, at stamp <t> ns (topic <name>): expected <what>".
uint64_t AssembleFrames(const McapReader& mcap, const DatasetHeader& header,
                        const std::map<uint16_t, int>& topic_of_channel,
                        const std::function<void(const SimFrame&)>& on_frame);

}  // namespace wb::internal
