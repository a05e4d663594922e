// How the studies' reports print numbers (study/report_format.h).

#include "study/report_format.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb {
namespace {

TEST(StudyReportFormat, PercentagesHaveTheirSignAndOneDigit) {
  EXPECT_EQ(Pct(12.34), "+12.3");
  EXPECT_EQ(Pct(0.0), "+0.0");
  EXPECT_EQ(Pct(-4.0), "-4.0");
}

TEST(StudyReportFormat, AValueNotMeasuredIsADashWhereTheReportSaysSo) {
  EXPECT_EQ(Fixed(0.12345, 3), "0.123");
  EXPECT_EQ(FixedOrDash(0.12345, 3), "0.123");
  EXPECT_EQ(FixedOrDash(std::nan(""), 3), "-");
  EXPECT_EQ(Significant(0.0012345), "0.00123");
  EXPECT_EQ(Significant(INFINITY), "-");
}

TEST(StudyReportFormat, NamesAreJoinedWithCommas) {
  EXPECT_EQ(JoinNames({"line", "circle"}), "line, circle");
  EXPECT_EQ(JoinNames({}), "");
}

}  // namespace
}  // namespace wb
