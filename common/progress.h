#pragma once

// A progress line for long work: what, how far, and an estimate of the time
// left from the rate so far. On a terminal the line is redrawn in place; into
// a file or a batch log (a Slurm job's, a CI's) it is printed as a plain line
// at the first update, then at most every plain_interval_s, and once at the
// end, so a log stays readable
// instead of holding one long line of carriage returns.

#include <cstdio>
#include <functional>
#include <string>

namespace wb {

// "45 s", "3 min 05 s", "2 h 07 min".
std::string FormatDuration(double seconds);

// "replays: 42.0 % (81 of 192), 3 min 05 s left" (no estimate before any progress).
std::string ProgressText(const std::string& what, double fraction, const std::string& detail, double elapsed_s);

class ProgressLine {
 public:
  using Clock = std::function<double()>;  // monotonic seconds

  // Redraws when `out` is a terminal.
  explicit ProgressLine(std::string what, std::FILE* out = stderr);
  // For tests: the choice of redrawing, the plain lines' interval and the clock given.
  ProgressLine(std::string what, std::FILE* out, bool redraw, double plain_interval_s, Clock clock);

  void Update(double fraction, const std::string& detail = "");
  // Ends a redrawn line, or prints the last state as a plain line.
  void Finish();

 private:
  std::string what_;
  std::FILE* out_;
  bool redraw_;
  double plain_interval_s_;
  Clock clock_;
  double start_s_;
  double last_plain_s_;
  std::string last_text_;
  bool last_printed_ = true;
};

}  // namespace wb
