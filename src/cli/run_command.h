#pragma once
// `xquad run`: one scenario, headless, to timeseries.csv and summary.json.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cli/exit_codes.h"

namespace xquad {

struct RunOptions {
  std::string scenario_path;      ///< empty: the embedded default
  std::string out_dir;            ///< empty: results/<scenario name>
  std::string plant;              ///< empty: the scenario's physics.plant
  std::vector<std::string> sets;  ///< "key.path=value" overrides, in order
  bool quiet = false;
};

/// Runs one scenario and writes its results; returns the exit code. Throws InputError on bad input,
/// before anything is written. `stop` holds the number of a caught signal, or 0.
/// `out_dir_used` (optional) receives the result folder, resolved. `before_writing` (optional) is called once the
/// scenario has loaded and before the result folder is made: a check of its own that throws leaves nothing behind,
/// and comes after the scenario's own errors.
int RunCommand(const RunOptions& opt, const std::atomic<int>* stop, std::string* out_dir_used = nullptr,
               const std::function<void()>& before_writing = nullptr);

}  // namespace xquad
