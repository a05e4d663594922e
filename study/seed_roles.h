#pragma once

// The split every figure of the bench keeps (docs/study.md): development
// seeds 1-3, on which parameters are chosen, and test seeds 100 and above,
// which are only reported. A figure says which kind of seed it comes from.

#include <cstdint>
#include <string>
#include <vector>

namespace wb {

inline constexpr uint64_t kFirstDevelopmentSeed = 1;
inline constexpr uint64_t kLastDevelopmentSeed = 3;
inline constexpr uint64_t kFirstTestSeed = 100;

enum class SeedRole { kDevelopment, kTest, kOther };

SeedRole RoleOf(uint64_t seed);

// "test", "development", "other", or a mix such as "development and test":
// the kinds among the seeds, in that order of listing.
std::string SeedRolesOf(const std::vector<uint64_t>& seeds);

}  // namespace wb
