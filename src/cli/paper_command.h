#pragma once
// `xquad paper`: the paper's section IV regenerated.

#include <atomic>
#include <string>

namespace xquad {

struct PaperCommandOptions {
  std::string out_dir = "results/paper";
  int jobs = 1;  ///< runs at once (the CLI takes 1 to 256); outputs are the same bytes whatever it is
};

/// Runs the reproduction and returns the exit code: 0, 3 when a run diverged, 128 + signal when stopped.
int PaperCommand(const PaperCommandOptions& opt, const std::atomic<int>* stop);

}  // namespace xquad
