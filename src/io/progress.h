#pragma once
// A progress line on stderr for a batch of runs (paper, sweep). On a terminal it rewrites itself with '\r';
// into a file or pipe it prints a line at most every few seconds, so logs stay short. Either way the last
// item prints a final line.

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace xquad {

class Progress {
 public:
  /// `label` starts every line ("paper", "sweep csens"); `unit` names the items ("runs", "cases").
  /// Disabled: prints nothing.
  Progress(std::string label, long long total, std::string unit, bool enabled);

  /// Counts one item as done; `detail` (e.g. which run) is shown after the count. Safe from any thread.
  void Done(const std::string& detail = "");

 private:
  std::string label_, unit_;
  long long total_;
  bool enabled_;
  bool terminal_;
  std::mutex mutex_;
  long long done_ = 0;
  size_t last_width_ = 0;  // characters of the last rewritten line, to blank out a longer one
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace xquad
