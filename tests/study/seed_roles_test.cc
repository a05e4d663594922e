// The development / test split of the seeds (study/seed_roles.h).

#include "study/seed_roles.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

TEST(SeedRoles, SeedsOneToThreeAreForDevelopmentAndAHundredOnForTesting) {
  EXPECT_EQ(RoleOf(1), SeedRole::kDevelopment);
  EXPECT_EQ(RoleOf(3), SeedRole::kDevelopment);
  EXPECT_EQ(RoleOf(4), SeedRole::kOther);
  EXPECT_EQ(RoleOf(99), SeedRole::kOther);
  EXPECT_EQ(RoleOf(100), SeedRole::kTest);
  EXPECT_EQ(RoleOf(0), SeedRole::kOther);
}

TEST(SeedRoles, AStudysSeedsAreDescribedByTheKindsAmongThem) {
  EXPECT_EQ(SeedRolesOf({100, 101}), "test");
  EXPECT_EQ(SeedRolesOf({1}), "development");
  EXPECT_EQ(SeedRolesOf({101, 2}), "development and test");
  EXPECT_EQ(SeedRolesOf({7, 1, 100}), "development, test and other");
}

}  // namespace
}  // namespace wb
