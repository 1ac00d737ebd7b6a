#pragma once
// What `xquad bench` measures: each case is one unit of work (a whole run, a formatting pass, a sweep), set up
// once and repeatable, so that Google Benchmark can time it and callgrind can count its instructions.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace xquad {

/// One benchmark: `once` does one iteration and returns how many items it processed (physics steps, formatted
/// numbers or sweep cases); it throws std::runtime_error when the work fails (a run that did not end ok).
struct BenchCase {
  std::string name;  ///< benchmark name, also the `benchmarks` entry of the report
  std::string unit;  ///< what an item is: "steps", "numbers" or "cases"
  std::function<long long()> once;
  std::function<void()> before = {};  ///< untimed set-up before each iteration; empty: none
};

/// Everything the cases share, loaded once: the paper's sine case on each plant, logged and not.
struct BenchSetup {
  std::string controller;       ///< controller.type of the sine case
  double dt_s = 0.0;            ///< its physics step [s]
  long long steps_per_run = 0;  ///< physics steps of one run of the sine case
  int log_columns = 0;          ///< columns of its timeseries.csv
  long long log_rows = 0;       ///< rows of its timeseries.csv (steps + 1: t = 0 is logged too)
  int sweep_cases = 0;          ///< cases of the one-step sweep that measures the per-case overhead
};

/// The cases in report order, and what they share. Temporary files go under `temp_dir` (one CSV, a sweep's
/// folder). `stop` (may be null) non-zero makes an iteration throw "interrupted".
std::vector<BenchCase> MakeBenchCases(const std::string& temp_dir, const std::atomic<int>* stop, BenchSetup* setup);

}  // namespace xquad
