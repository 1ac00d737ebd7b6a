#pragma once
// `xquad validate`: one scenario on the three plants, to validation.json and report.md.

#include <atomic>
#include <string>
#include <vector>

namespace xquad {

struct ValidateOptions {
  std::string scenario_path;      ///< required
  std::string out_dir;            ///< empty: results/<scenario name>/validation
  std::vector<std::string> sets;  ///< "key.path=value" overrides, in order
  bool quiet = false;             ///< no report on stdout
};

/// Cross-validates one scenario and writes its results; returns 0 when the checks pass, 1 when they fail,
/// 3 when a run diverged. Throws InputError on bad input, before anything is written. An interrupted
/// validation writes nothing and returns 128 + the signal.
int ValidateCommand(const ValidateOptions& opt, const std::atomic<int>* stop);

}  // namespace xquad
