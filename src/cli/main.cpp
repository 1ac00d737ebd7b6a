// xquad: the command line. Parses options, dispatches to a command, maps errors to exit codes.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <new>
#include <stdexcept>

#include "bench/bench.h"
#include "cli/paper_command.h"
#include "cli/render_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "cli/validate_command.h"
#include "config/data_dir.h"
#include "config/input_error.h"
#include "control/controller_registry.h"
#include "disturbance/disturbance_registry.h"
#include "scenario/plugin.h"
#include "xquad/version.h"

namespace {

// The registries' rows, for `xquad run --help`.
std::string RegisteredTypesText() {
  std::string text = "controller.type (registered):\n";
  for (const xquad::ControllerRow& r : xquad::ControllerTypes())
    text += std::string("  ") + r.type + ": " + r.summary + "\n";
  text += "disturbances[i].type (registered; `disturbance:` is one point_force):\n";
  for (const xquad::DisturbanceRow& r : xquad::DisturbanceTypes())
    text += std::string("  ") + r.type + ": " + r.summary + "\n";
  return text;
}

// The number of the signal that asked us to stop; the step loop polls it at step boundaries.
std::atomic<int> g_stop_signal{0};

extern "C" void OnStopSignal(int sig) { g_stop_signal.store(sig); }

// --plugin LIB.so, repeatable: loaded before the scenario, so its types can be named there.
void AddPluginOption(CLI::App* cmd, std::vector<std::string>* plugins) {
  cmd->add_option("--plugin", *plugins, "Load a plug-in (a shared library built against the xquad package); repeatable")
      ->allow_extra_args(false)
      ->take_all();
}

// --set key.path=value, repeatable; one value per --set, so a positional after it stays positional.
void AddSetOption(CLI::App* cmd, std::vector<std::string>* sets) {
  cmd->add_option("--set", *sets,
                  "Override a scenario key: key.path=value, the value parsed as YAML; a map merges into the map "
                  "there (controller.roll={kp: 0.1} keeps kd), a scalar or list replaces, null removes a key (it takes "
                  "its default again); repeatable")
      ->allow_extra_args(false)
      ->take_all();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace xquad;
  // First: a signal from here on stops the work at a step boundary instead of killing the process.
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  CLI::App app{
      "xquad: a quadcopter attitude-control testbed on the Bullet physics engine\n"
      "(Tamami et al. 2014, PD and PD + Active Force Control for an x-configuration quadcopter)"};
  app.set_version_flag("--version", kVersion);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok; 1 a check failed (validate); 2 bad input (the message names FILE:LINE:COL or the option;\n"
      "nothing written); 3 the run diverged; 70 an internal error (a bug: please report it); 74 the environment\n"
      "(a file that cannot be written, a missing program such as ffmpeg); 130/143 stopped by SIGINT/SIGTERM.");

  RunOptions run;
  bool render_after_run = false;
  CLI::App* run_cmd = app.add_subcommand("run", "Run one scenario headless: timeseries.csv and summary.json");
  run_cmd->add_option("scenario", run.scenario_path,
                      "Scenario YAML (default: the embedded paper sine case); a relative path not found from the "
                      "working directory is looked up in the data folder (" +
                          (DataDir().empty() ? DataDirSearchText() : DataDir()) + ")");
  run_cmd->add_option("--out", run.out_dir, "Result folder (default: results/<scenario name>)");
  run_cmd->add_option("--plant", run.plant, "Plant model, overrides physics.plant")
      ->check(CLI::IsMember({"bullet", "rigid", "paper"}));
  std::vector<std::string> plugins;
  AddSetOption(run_cmd, &run.sets);
  AddPluginOption(run_cmd, &plugins);
  run_cmd->add_flag("-q,--quiet", run.quiet, "No summary line on stderr");
  run_cmd->add_flag("--render", render_after_run, "Then render the run: video.mp4 and frames/ (as `xquad render`)");
  run_cmd->footer(RegisteredTypesText());

  ValidateOptions validate;
  CLI::App* validate_cmd = app.add_subcommand(
      "validate", "Cross-validate one scenario on the bullet, rigid and paper plants: validation.json, report.md");
  validate_cmd->add_option("scenario", validate.scenario_path, "Scenario YAML (else looked up in the data folder)")
      ->required();
  validate_cmd->add_option("--out", validate.out_dir, "Result folder (default: results/<scenario name>/validation)");
  AddSetOption(validate_cmd, &validate.sets);
  AddPluginOption(validate_cmd, &plugins);
  validate_cmd->add_flag("-q,--quiet", validate.quiet, "No report on stdout");

  PaperCommandOptions paper;
  CLI::App* paper_cmd = app.add_subcommand(
      "paper", "Regenerate the paper's section IV: paper_table.md/.csv and fig_*.png (16 runs + torque-form AFC)");
  paper_cmd->add_option("--out", paper.out_dir, "Result folder")->capture_default_str();
  paper_cmd->add_option("-j,--jobs", paper.jobs, "Runs at once (outputs are the same bytes whatever N)")
      ->check(CLI::Range(1, 256));

  SweepCommandOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Run every case of a sweep file: results.csv in case order");
  sweep_cmd->add_option("sweep", sweep.sweep_path, "Sweep YAML (base, set, grid; else looked up in the data folder)")
      ->required();
  AddPluginOption(sweep_cmd, &plugins);
  sweep_cmd->add_option("--out", sweep.out_dir, "Result folder (default: results/<sweep name>)");
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "Cases at once (outputs are the same bytes whatever N)")
      ->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--shard", sweep.shard, "Run only the cases with number mod N = K (K counts from 0)")
      ->type_name("K/N");
  sweep_cmd->add_flag("--resume", sweep.resume,
                      "Go on from the cases an interrupted run of the same sweep into the same folder finished "
                      "(same bytes out); a changed sweep is refused");

  MergeCommandOptions merge;
  CLI::App* merge_cmd = app.add_subcommand("merge", "Merge the results of sweep shards into one results.csv");
  merge_cmd->add_option("dirs", merge.shard_dirs, "Result folders of `xquad sweep --shard K/N`")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge_cmd->add_option("--out", merge.out_dir, "Folder of the merged results")->required();

  BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand(
      "bench", "Physics steps per second of the step loop on each plant and of a bare Bullet step (paper sine case)");
  bench_cmd->add_flag("--json", bench.json, "A JSON object on stdout instead of a table");
  bench_cmd->add_option("--min-time-s", bench.min_time_s, "Least measuring time of each repetition [s]")
      ->capture_default_str();
  bench_cmd->add_option("--repetitions", bench.repetitions, "Repetitions of each benchmark; their median is reported")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  std::string bench_case;
  long long bench_iterations = 1;
  bench_cmd->add_option("--case", bench_case, "Run only this benchmark, untimed, for an instruction count")->group("");
  bench_cmd->add_option("--iterations", bench_iterations, "Iterations of --case")
      ->group("")
      ->check(CLI::Range(0, 1000000));

  RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "Render a run folder's logged states: video.mp4 (H.264, via ffmpeg) and frames/frame_NNNNN.png");
  render_cmd->add_option("rundir", render.run_dir, "Result folder of `xquad run` (timeseries.csv, summary.json)")
      ->required();
  render_cmd->add_option("--fps", render.fps, "Video frames per simulated second; frame k shows t = k/fps")
      ->capture_default_str();
  render_cmd->add_option("--png-every", render.png_every,
                         "A PNG of every K-th video frame (default: one per simulated second)");
  render_cmd->add_option("--width", render.width, "Frame width [px], even")->capture_default_str();
  render_cmd->add_option("--height", render.height, "Frame height [px], even")->capture_default_str();
  std::vector<std::string> camera_names;
  for (const auto& entry : kCameraNames) camera_names.emplace_back(entry.second);
  render_cmd
      ->add_option_function<std::string>(
          "--camera",
          [&render](const std::string& name) {
            for (const auto& [view, view_name] : kCameraNames) {
              if (name == view_name) render.camera = view;
            }
          },
          "chase (behind the airframe, following it), fixed (at the origin), top or side (following it)")
      ->check(CLI::IsMember(camera_names))
      ->default_str("chase");
  render_cmd->add_option("--ghost", render.ghost_dir,
                         "A second run folder drawn translucent over the first (same span and rotor count)");
  render_cmd->add_flag("!--no-hud", render.hud, "No HUD: the 3-D view alone, without text, bars or error strip");

  // CLI11 would say only "A subcommand is required" for `xquad bogus`.
  const auto known = [&](const char* name) {
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == name) return true;
    }
    return false;
  };
  // Bare `xquad`: what there is to do, one line a command, then the usual exit for a missing command (2).
  if (argc == 1) {
    std::fprintf(stderr,
                 "%s\n\nUsage: xquad COMMAND [OPTIONS]  (xquad COMMAND --help lists its options)\n\nCommands:\n",
                 app.get_description().c_str());
    for (const CLI::App* sub : app.get_subcommands({}))
      std::fprintf(stderr, "  %-9s %s\n", sub->get_name().c_str(), sub->get_description().c_str());
    std::fprintf(stderr, "\nerror: xquad: a command is required\n");
    return kExitBadInput;
  }
  if (argc >= 2 && argv[1][0] != '-' && !known(argv[1])) {
    std::fprintf(stderr,
                 "error: unknown command '%s' (commands: run, validate, paper, sweep, merge, bench, render; "
                 "see --help)\n",
                 argv[1]);
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string command = argc >= 2 && known(argv[1]) ? std::string("xquad ") + argv[1] : "xquad";
    std::fprintf(stderr, "error: %s: %s\nRun %s --help for more information.\n", command.c_str(), e.what(),
                 command.c_str());
    return kExitBadInput;
  }

  try {
    // Test-only: proves that an internal error is told apart from bad input (exit 70, nothing written).
    if (std::getenv("XQUAD_TEST_INTERNAL_ERROR") != nullptr) throw std::logic_error("XQUAD_TEST_INTERNAL_ERROR is set");
    CheckDataDirEnvironment();
    for (const std::string& p : plugins) LoadPlugin(p, "--plugin");
    if (run_cmd->parsed()) {
      // --render: the render module, its options, font and ffmpeg are checked after the scenario (bad input is the
      // user's to fix first: exit 2 before 74) and before the run, so that a missing one costs no run and writes
      // nothing.
      std::function<void()> check_render;
      if (render_after_run) check_render = [&render] { CheckRenderCommand(render); };
      std::string run_dir;
      const int rc = RunCommand(run, &g_stop_signal, &run_dir, check_render);
      // --render: the frames and video of what was logged, also of a diverged run (up to where it diverged).
      if (!render_after_run || (rc != kExitOk && rc != kExitDiverged)) return rc;
      render.run_dir = run_dir;
      const int render_rc = RenderCommand(render, &g_stop_signal);
      return render_rc != kExitOk ? render_rc : rc;
    }
    if (paper_cmd->parsed()) return PaperCommand(paper, &g_stop_signal);
    if (sweep_cmd->parsed()) return SweepCommand(sweep, &g_stop_signal);
    if (validate_cmd->parsed()) return ValidateCommand(validate, &g_stop_signal);
    if (merge_cmd->parsed()) return MergeCommand(merge);
    if (bench_cmd->parsed() && !bench_case.empty()) {
      std::printf("%lld\n", RunBenchCase(bench_case, bench_iterations));
      return kExitOk;
    }
    if (bench_cmd->parsed()) {
      const int code = RunBench(bench, &g_stop_signal);
      return code == kBenchInterrupted ? StoppedExitCode(&g_stop_signal) : code;
    }
    if (render_cmd->parsed()) return RenderCommand(render, &g_stop_signal);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const EnvironmentError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitEnvironment;
  } catch (const std::filesystem::filesystem_error& e) {  // the file system refused, whatever the command
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitEnvironment;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory\n");
    return kExitEnvironment;
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "error: internal error: %s\nThis is a bug in xquad %s: please report it with the command line and "
                 "the scenario.\n",
                 e.what(), kVersion);
    return kExitInternal;
  }
  return kExitOk;
}
