#include "io/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <utility>

namespace xquad {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kTerminalEvery = std::chrono::milliseconds(100);  // fast enough to look live, cheap for 1e6 cases
constexpr auto kLogEvery = std::chrono::seconds(5);              // a line per 5 s keeps a CI log readable

}  // namespace

Progress::Progress(std::string label, long long total, std::string unit, bool enabled)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled),
      terminal_(isatty(fileno(stderr)) != 0),
      last_print_(Clock::now()) {}

void Progress::Done(const std::string& detail) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  const bool last = done_ >= total_;
  const Clock::time_point now = Clock::now();
  if (!last && now - last_print_ < (terminal_ ? Clock::duration(kTerminalEvery) : Clock::duration(kLogEvery))) {
    return;
  }
  last_print_ = now;
  std::string line = fmt::format("{}: {}/{} {} done", label_, done_, total_, unit_);
  if (!detail.empty()) line += fmt::format(" (last: {})", detail);
  if (terminal_) {
    const size_t width = line.size();
    if (width < last_width_) line.append(last_width_ - width, ' ');
    last_width_ = width;
    std::fprintf(stderr, "\r%s%s", line.c_str(), last ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace xquad
