#include "cli/run_command.h"

#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <filesystem>

#include "io/csv.h"
#include "io/output_dir.h"
#include "io/summary.h"
#include "scenario/scenario.h"
#include "sim/run_warnings.h"
#include "sim/simulation.h"

namespace xquad {

int RunCommand(const RunOptions& opt, const std::atomic<int>* stop, std::string* out_dir_used,
               const std::function<void()>& before_writing) {
  std::vector<Override> overrides;
  for (const std::string& text : opt.sets) overrides.push_back(ParseOverride(text));
  if (!opt.plant.empty()) overrides.push_back({"physics.plant", opt.plant, "--plant"});  // last: it wins
  const Scenario scenario = LoadScenario(opt.scenario_path, overrides);
  for (const std::string& w : scenario.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (before_writing) before_writing();
  const std::string out_dir =
      opt.out_dir.empty() ? (std::filesystem::path("results") / scenario.name).string() : opt.out_dir;

  if (out_dir_used != nullptr) *out_dir_used = out_dir;
  OutputDir out(out_dir, "--out");
  CsvWriter csv(out.Staged("timeseries.csv"));
  const RunResult result = Simulate(scenario, &csv, stop);
  csv.Close();
  WriteJsonFile(out.Staged("summary.json"), SummaryJson(scenario, result));
  out.Commit();

  if (!opt.quiet) std::fprintf(stderr, "%s\n", RunSummaryLine(scenario, result, out_dir).c_str());
  // Warnings are printed with --quiet too: they are about the settings, not progress.
  for (const std::string& w : RunWarnings(scenario, result)) std::fprintf(stderr, "warning: %s\n", w.c_str());
  switch (result.status) {
    case RunStatus::kOk:
      return kExitOk;
    case RunStatus::kDiverged:
      std::fprintf(stderr, "error: %s\n", result.message.c_str());
      return kExitDiverged;
    case RunStatus::kInterrupted:
      return StoppedExitCode(stop);
  }
  return kExitOk;
}

}  // namespace xquad
