#pragma once

// The "whiskerbench" metadata record of a dataset (docs/dataset.md), parsed
// and checked for DatasetReader.

#include <map>
#include <string>

#include "io/dataset_reader.h"

namespace wb::internal {

// The header from the record's entries. Throws std::runtime_error
// "DatasetReader: '<path>': metadata 'whiskerbench' key '<key>' <what>: expected <what>".
DatasetHeader ParseDatasetHeader(const std::string& path,
                                 const std::map<std::string, std::string>& entries);

}  // namespace wb::internal
