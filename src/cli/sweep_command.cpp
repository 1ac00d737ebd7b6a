#include "cli/sweep_command.h"

#include <cstdio>

#include "cli/run_command.h"
#include "cli/exit_codes.h"
#include "io/progress.h"
#include "sweep/sweep.h"

namespace xquad {

int SweepCommand(const SweepCommandOptions& opt, const std::atomic<int>* stop) {
  const Sweep sweep = LoadSweep(opt.sweep_path);
  SweepOptions o;
  o.out_dir = opt.out_dir;
  o.jobs = opt.jobs;
  const SweepSummary s = RunSweep(sweep, o, stop);
  if (s.interrupted) {
    std::fprintf(stderr, "sweep: interrupted; %s left as it was\n", s.out_dir.c_str());
    return StoppedExitCode(stop);
  }
  std::fprintf(stderr, "sweep %s: %lld cases (%lld diverged) -> %s/results.csv\n", sweep.name.c_str(), s.cases,
               s.diverged, s.out_dir.c_str());
  return kExitOk;
}

}  // namespace xquad
