#include "study/seed_list.h"

#include <cctype>
#include <stdexcept>

namespace wb {
namespace {

// Seeds are counted in the millions at most; a longer range is a typo.
constexpr uint64_t kMaxRangeSeeds = 1000000;

[[noreturn]] void Refuse(const std::string& text, const std::string& item, const std::string& why) {
  throw std::invalid_argument("seeds '" + text + "': " + (item.empty() ? std::string("an empty item") : "'" + item + "'") +
                              " " + why + "; expected a seed, a range A-B or a list of them, e.g. 100-119 or 1,2,5");
}

uint64_t ParseSeed(const std::string& text, const std::string& item, const std::string& digits) {
  if (digits.empty() || digits.size() > 19) Refuse(text, item, "is not a seed");
  for (char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) Refuse(text, item, "is not a seed");
  }
  return std::stoull(digits);
}

}  // namespace

std::vector<uint64_t> ParseSeedList(const std::string& text) {
  std::vector<uint64_t> seeds;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t dash = item.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(ParseSeed(text, item, item));
    } else {
      const uint64_t first = ParseSeed(text, item, item.substr(0, dash));
      const uint64_t last = ParseSeed(text, item, item.substr(dash + 1));
      if (last < first) Refuse(text, item, "runs backwards");
      if (last - first >= kMaxRangeSeeds) Refuse(text, item, "is more than a million seeds");
      for (uint64_t s = first; s <= last; ++s) seeds.push_back(s);
    }
    if (comma == std::string::npos) return seeds;
    start = comma + 1;
  }
}

}  // namespace wb
