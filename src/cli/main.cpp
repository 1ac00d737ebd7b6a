// xquad: the command line. Parses options, dispatches to a command, maps errors to exit codes.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/run_command.h"
#include "cli/validate_command.h"
#include "scenario/input_error.h"
#include "xquad/version.h"

namespace {

// The number of the signal that asked us to stop; the step loop polls it at step boundaries.
std::atomic<int> g_stop_signal{0};

extern "C" void OnStopSignal(int sig) { g_stop_signal.store(sig); }

}  // namespace

int main(int argc, char** argv) {
  using namespace xquad;
  CLI::App app{"xquad: a quadcopter attitude-control testbed on the Bullet physics engine\n"
               "(Tamami et al. 2014, PD and PD + Active Force Control for an x-configuration quadcopter)"};
  app.set_version_flag("--version", kVersion);
  app.require_subcommand(1);

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run one scenario headless: timeseries.csv and summary.json");
  run_cmd->add_option("scenario", run.scenario_path, "Scenario YAML (default: the embedded paper sine case)")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "Result folder (default: results/<scenario name>)");
  run_cmd->add_option("--plant", run.plant, "Plant model, overrides physics.plant")
      ->check(CLI::IsMember({"bullet", "rigid", "paper"}));
  run_cmd->add_option("--set", run.sets, "Override a scenario key: key.path=value (value parsed as YAML)")
      ->take_all();
  run_cmd->add_flag("-q,--quiet", run.quiet, "No summary line on stderr");

  ValidateOptions validate;
  CLI::App* validate_cmd = app.add_subcommand(
      "validate", "Cross-validate one scenario on the bullet, rigid and paper plants: validation.json, report.md");
  validate_cmd->add_option("scenario", validate.scenario_path, "Scenario YAML")->required()->check(CLI::ExistingFile);
  validate_cmd->add_option("--out", validate.out_dir, "Result folder (default: results/<scenario name>/validation)");
  validate_cmd->add_option("--set", validate.sets, "Override a scenario key: key.path=value (value parsed as YAML)")
      ->take_all();
  validate_cmd->add_flag("-q,--quiet", validate.quiet, "No report on stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  try {
    if (run_cmd->parsed()) return RunCommand(run, &g_stop_signal);
    if (validate_cmd->parsed()) return ValidateCommand(validate, &g_stop_signal);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}
