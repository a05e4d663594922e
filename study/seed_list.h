#pragma once

// Seeds as a sweep names them: "100-119" (a range, both ends included),
// "1,2,5" (a list) or both ("100-104,110").

#include <cstdint>
#include <string>
#include <vector>

namespace wb {

// The seeds in the order written. Throws std::invalid_argument naming the bad
// item and what is expected.
std::vector<uint64_t> ParseSeedList(const std::string& text);

}  // namespace wb
