#include "study/seed_roles.h"

namespace wb {

SeedRole RoleOf(uint64_t seed) {
  if (seed >= kFirstTestSeed) return SeedRole::kTest;
  if (seed >= kFirstDevelopmentSeed && seed <= kLastDevelopmentSeed) return SeedRole::kDevelopment;
  return SeedRole::kOther;
}

std::string SeedRolesOf(const std::vector<uint64_t>& seeds) {
  bool development = false, test = false, other = false;
  for (uint64_t seed : seeds) {
    const SeedRole role = RoleOf(seed);
    development |= role == SeedRole::kDevelopment;
    test |= role == SeedRole::kTest;
    other |= role == SeedRole::kOther;
  }
  std::vector<std::string> names;
  if (development) names.push_back("development");
  if (test) names.push_back("test");
  if (other) names.push_back("other");
  std::string roles;
  for (size_t i = 0; i < names.size(); ++i) {
    roles += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return roles;
}

}  // namespace wb
