// Seeds as sweeps write them (study/seed_list.h).

#include "study/seed_list.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/common/broken_rule.h"

namespace wb {
namespace {

std::string Refusal(const std::string& text) {
  return InvalidArgumentOf([&] { ParseSeedList(text); });
}

TEST(SeedList, ARangeIncludesBothEnds) {
  EXPECT_EQ(ParseSeedList("100-103"), (std::vector<uint64_t>{100, 101, 102, 103}));
}

TEST(SeedList, ListsAndRangesMixInTheOrderWritten) {
  EXPECT_EQ(ParseSeedList("7,1-2,100"), (std::vector<uint64_t>{7, 1, 2, 100}));
  EXPECT_EQ(ParseSeedList("5"), (std::vector<uint64_t>{5}));
}

TEST(SeedList, ABackwardRangeIsRefusedByName) {
  EXPECT_EQ(Refusal("1,119-100"),
            "seeds '1,119-100': '119-100' runs backwards; expected a seed, a range A-B or a list of them, e.g. "
            "100-119 or 1,2,5");
}

TEST(SeedList, WhatIsNoSeedIsRefusedByName) {
  EXPECT_EQ(Refusal("1,x"), "seeds '1,x': 'x' is not a seed; expected a seed, a range A-B or a list of them, e.g. "
                            "100-119 or 1,2,5");
  EXPECT_EQ(Refusal("1,,2").substr(0, 27), "seeds '1,,2': an empty item");
  EXPECT_EQ(Refusal("-5").substr(0, 25), "seeds '-5': '-5' is not a");
}

TEST(SeedList, AMillionSeedsInOneRangeIsATypo) {
  EXPECT_EQ(Refusal("0-1000000").substr(0, 51), "seeds '0-1000000': '0-1000000' is more than a milli");
  EXPECT_EQ(ParseSeedList("1-1000000").size(), 1000000u);
}

}  // namespace
}  // namespace wb
