#include "common/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace wb {
namespace {

// What a ProgressLine wrote into a temporary file.
std::string Written(std::FILE* f) {
  std::string text(static_cast<size_t>(std::ftell(f)), '\0');
  std::rewind(f);
  text.resize(std::fread(text.data(), 1, text.size(), f));
  return text;
}

TEST(Progress, DurationsReadInSecondsMinutesOrHours) {
  EXPECT_EQ(FormatDuration(44.6), "45 s");
  EXPECT_EQ(FormatDuration(185.0), "3 min 05 s");
  EXPECT_EQ(FormatDuration(7620.0), "2 h 07 min");
  EXPECT_EQ(FormatDuration(-3.0), "0 s");
}

TEST(Progress, TimeLeftComesFromTheRateSoFar) {
  EXPECT_EQ(ProgressText("replays", 0.25, "48 of 192", 60.0), "replays: 25.0 % (48 of 192), 3 min 00 s left");
  EXPECT_EQ(ProgressText("replays", 0.0, "", 5.0), "replays: 0.0 %");
  EXPECT_EQ(ProgressText("replays", 1.0, "", 90.0), "replays: 100.0 %, 1 min 30 s");
}

TEST(Progress, IntoALogItPrintsPlainLinesNoOftenerThanTheIntervalAndTheLastOne) {
  std::FILE* f = std::tmpfile();
  double now_s = 0.0;
  ProgressLine line("simulating", f, /*redraw=*/false, /*plain_interval_s=*/30.0, [&] { return now_s; });
  line.Update(0.1);  // the first update is printed
  now_s = 10.0;
  line.Update(0.2);  // 10 s later: not yet
  now_s = 31.0;
  line.Update(0.5);
  now_s = 40.0;
  line.Update(0.6);
  line.Finish();  // the last state, not printed before
  EXPECT_EQ(Written(f),
            "simulating: 10.0 %, 0 s left\n"
            "simulating: 50.0 %, 31 s left\n"
            "simulating: 60.0 %, 27 s left\n");
  std::fclose(f);
}

TEST(Progress, OnATerminalItRedrawsOneLineInPlace) {
  std::FILE* f = std::tmpfile();
  double now_s = 0.0;
  ProgressLine line("replaying S2", f, /*redraw=*/true, 30.0, [&] { return now_s; });
  now_s = 2.0;
  line.Update(0.5);
  line.Finish();
  const std::string written = Written(f);
  EXPECT_EQ(written.substr(0, 34), "\rreplaying S2: 50.0 %, 2 s left   ");
  EXPECT_EQ(written.back(), '\n');
  EXPECT_EQ(written.find('\n'), written.size() - 1);
  std::fclose(f);
}

}  // namespace
}  // namespace wb
