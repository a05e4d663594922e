#include "common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

namespace wb {
namespace {

// A Slurm or CI log gets a line about every half minute.
constexpr double kPlainInterval_s = 30.0;

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string FormatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

std::string ProgressText(const std::string& what, double fraction, const std::string& detail, double elapsed_s) {
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.1f %%", 100.0 * fraction);
  std::string text = what + ": " + percent;
  if (!detail.empty()) text += " (" + detail + ")";
  if (fraction > 0.0 && fraction < 1.0) {
    text += ", " + FormatDuration(elapsed_s * (1.0 - fraction) / fraction) + " left";
  } else if (fraction >= 1.0) {
    text += ", " + FormatDuration(elapsed_s);
  }
  return text;
}

ProgressLine::ProgressLine(std::string what, std::FILE* out)
    : ProgressLine(std::move(what), out, ::isatty(::fileno(out)) == 1, kPlainInterval_s, SteadySeconds) {}

ProgressLine::ProgressLine(std::string what, std::FILE* out, bool redraw, double plain_interval_s, Clock clock)
    : what_(std::move(what)),
      out_(out),
      redraw_(redraw),
      plain_interval_s_(plain_interval_s),
      clock_(std::move(clock)),
      start_s_(clock_()),
      last_plain_s_(start_s_ - plain_interval_s) {}  // the first update is printed

void ProgressLine::Update(double fraction, const std::string& detail) {
  const double now_s = clock_();
  last_text_ = ProgressText(what_, fraction, detail, now_s - start_s_);
  if (redraw_) {
    // Padding clears what a longer earlier line left behind.
    std::fprintf(out_, "\r%-78s", last_text_.c_str());
    std::fflush(out_);
    return;
  }
  last_printed_ = now_s - last_plain_s_ >= plain_interval_s_;
  if (last_printed_) {
    std::fprintf(out_, "%s\n", last_text_.c_str());
    std::fflush(out_);
    last_plain_s_ = now_s;
  }
}

void ProgressLine::Finish() {
  if (redraw_) {
    std::fprintf(out_, "\n");
  } else if (!last_printed_ && !last_text_.empty()) {
    std::fprintf(out_, "%s\n", last_text_.c_str());
  }
  std::fflush(out_);
}

}  // namespace wb
