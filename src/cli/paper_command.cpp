#include "cli/paper_command.h"

#include <cstdio>

#include "cli/exit_codes.h"
#include "cli/run_command.h"
#include "io/progress.h"
#include "paper/paper_reproduction.h"

namespace xquad {

int PaperCommand(const PaperCommandOptions& opt, const std::atomic<int>* stop) {
  PaperOptions p;
  p.out_dir = opt.out_dir;
  p.jobs = opt.jobs;
  const PaperSummary s = ReproducePaper(p, stop);
  if (s.interrupted) {
    std::fprintf(stderr, "paper: interrupted; %s left as it was\n", opt.out_dir.c_str());
    return StoppedExitCode(stop);
  }
  int holding = 0;
  for (const ClaimCheck& c : s.claims) holding += c.holds ? 1 : 0;
  std::fprintf(stderr, "paper: %d runs -> %s/paper_table.md; %d of %zu of the paper's claims hold in our runs\n",
               s.runs, opt.out_dir.c_str(), holding, s.claims.size());
  if (s.diverged > 0) {
    std::fprintf(stderr, "error: %d of %d runs diverged (see paper_table.csv's status column)\n", s.diverged, s.runs);
    return kExitDiverged;
  }
  return kExitOk;
}

}  // namespace xquad
