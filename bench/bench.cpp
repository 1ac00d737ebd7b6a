#include "bench/bench.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_cases.h"
#include "config/data_dir.h"
#include "config/input_error.h"
#include "io/csv.h"
#include "io/summary.h"
#include "plant/bullet_bare.h"
#include "render/render_module.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"
#include "xquad/version.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

// The rates of the report, in report order: the benchmark's name, and the report key of its rate.
struct Case {
  const char* name;
  const char* key;
};
constexpr Case kCases[] = {
    {"bullet", "bullet_steps_per_s"},
    {"rigid", "rigid_steps_per_s"},
    {"paper", "paper_steps_per_s"},
    {"bullet_logged", "bullet_logged_steps_per_s"},
    {"bare_bullet", "bare_bullet_steps_per_s"},
    {"rigid_plant_only", "rigid_plant_only_steps_per_s"},
    {"bullet_plant_only", "bullet_plant_only_steps_per_s"},
};

// Drawing, not stepping: frames per second of `xquad render`'s default frame, encoding excluded (no ffmpeg).
constexpr int kRenderWidth = 640, kRenderHeight = 480;

constexpr double kMaxWarmupS = 0.1;  // untimed run-in of each benchmark [s]

bool Stopped(const std::atomic<int>* stop) { return stop != nullptr && stop->load() != 0; }

// One benchmark iteration = one iteration of the case.
void BenchOne(benchmark::State& state, const BenchCase* c) {
  long long items = 0;
  for (auto _ : state) {
    try {
      if (c->before) {
        state.PauseTiming();
        c->before();
        state.ResumeTiming();
      }
      items += c->once();
    } catch (const std::runtime_error& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  state.SetItemsProcessed(items);
}

// A folder of its own for the temporary files, removed on scope exit.
struct TempDir {
  TempDir() : path(fs::temp_directory_path() / ("xquad_bench_" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

// The sine case's run folder, as `xquad run` writes it under `temp_dir`.
std::string SineRunDir(const std::string& temp_dir) {
  const fs::path dir = fs::path(temp_dir) / "render_run";
  fs::create_directories(dir);
  const Scenario s = LoadScenario((fs::path(DataDir()) / "scenarios" / "paper" / "sine.yaml").string(), {});
  CsvWriter csv((dir / "timeseries.csv").string());
  const RunResult r = Simulate(s, &csv);
  csv.Close();
  WriteJsonFile((dir / "summary.json").string(), SummaryJson(s, r));
  return dir.string();
}

// One iteration = one video frame drawn as `xquad render` draws it by default (chase camera, HUD text and error
// strip, 30 fps frame times in turn), read back from OSMesa; nothing is encoded or written. The render module
// draws it (render_module.h).
BenchCase RenderCase(const std::string& temp_dir, const std::atomic<int>* stop) {
  const std::function<void()> draw =
      LoadRenderModule().frame_drawer(SineRunDir(temp_dir), 30.0, kRenderWidth, kRenderHeight);
  return {"render", "frames", [draw, stop]() -> long long {
            if (Stopped(stop)) throw std::runtime_error("interrupted");
            draw();
            return 1;
          }};
}

// Keeps the runs instead of printing them.
class Collector final : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& c) override {
    cpu_count = c.cpu_info.num_cpus;
    cpu_mhz = c.cpu_info.cycles_per_second / 1e6;
    scaling = c.cpu_info.scaling;
    load_avg = c.cpu_info.load_avg;
    host = c.sys_info.name;
    return true;
  }
  void ReportRuns(const std::vector<Run>& report) override {
    for (const Run& r : report) {
      if (r.error_occurred) {
        errors.push_back(r.run_name.function_name + ": " + r.error_message);
      } else if (r.run_type == Run::RT_Iteration) {
        runs[r.run_name.function_name].push_back(r);
      }
    }
  }

  int cpu_count = 0;
  double cpu_mhz = 0.0;
  benchmark::CPUInfo::Scaling scaling = benchmark::CPUInfo::UNKNOWN;
  std::vector<double> load_avg;
  std::string host;
  std::map<std::string, std::vector<Run>> runs;  // by benchmark name, one per repetition
  std::vector<std::string> errors;
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const char* ScalingName(benchmark::CPUInfo::Scaling s) {
  switch (s) {
    case benchmark::CPUInfo::ENABLED:
      return "enabled";
    case benchmark::CPUInfo::DISABLED:
      return "disabled";
    case benchmark::CPUInfo::UNKNOWN:
      break;
  }
  return "unknown";
}

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

namespace {

// Median over repetitions of a per-repetition quantity of two benchmarks' runs, paired by repetition.
template <class F>
double PairedMedian(const std::vector<benchmark::BenchmarkReporter::Run>& a,
                    const std::vector<benchmark::BenchmarkReporter::Run>& b, F&& f) {
  std::vector<double> v;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) v.push_back(f(a[i], b[i]));
  return v.empty() ? NAN : Median(v);
}

// Process CPU time per iteration [s].
double CpuPerIteration(const benchmark::BenchmarkReporter::Run& r) {
  return r.cpu_accumulated_time / static_cast<double>(r.iterations);
}
// Wall time per iteration [s].
double WallPerIteration(const benchmark::BenchmarkReporter::Run& r) {
  return r.real_accumulated_time / static_cast<double>(r.iterations);
}

nlohmann::ordered_json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

}  // namespace

nlohmann::ordered_json MeasureBench(const BenchOptions& opt, const std::atomic<int>* stop) {
  if (!(opt.min_time_s > 0.0) || !std::isfinite(opt.min_time_s)) {
    throw InputError(fmt::format("error: --min-time-s: {} is not a positive number of seconds", opt.min_time_s));
  }
  if (opt.repetitions < 1) {
    throw InputError(fmt::format("error: --repetitions: {} is not a positive count", opt.repetitions));
  }
  LoadRenderModule();  // the render case's: a missing module is exit 74 before anything is measured
  const TempDir temp;
  BenchSetup setup;
  std::vector<BenchCase> cases = MakeBenchCases(temp.path.string(), stop, &setup);
  cases.push_back(RenderCase(temp.path.string(), stop));

  // Wall clock, as a user waits for a run. Repetitions are interleaved (every benchmark once, then again), so
  // that a burst of load from the other processes of a shared machine hits all of them alike. The untimed
  // warm-up takes the first-touch page faults of Bullet's pools, which would otherwise slow whichever runs first.
  const double warmup_s = std::min(opt.min_time_s, kMaxWarmupS);
  Collector collector;
  for (int rep = 0; rep < opt.repetitions && !Stopped(stop); ++rep) {
    benchmark::ClearRegisteredBenchmarks();  // the registry is global: start from an empty one, leave it empty
    for (const BenchCase& c : cases) {
      benchmark::RegisterBenchmark(c.name.c_str(), BenchOne, &c)
          ->MinWarmUpTime(warmup_s)
          ->MinTime(opt.min_time_s)
          ->UseRealTime();
    }
    benchmark::RunSpecifiedBenchmarks(&collector);
  }
  benchmark::ClearRegisteredBenchmarks();

  nlohmann::ordered_json report;
  const bool interrupted = Stopped(stop);
  if (!interrupted && !collector.errors.empty()) {
    throw std::runtime_error("bench: " + collector.errors.front());
  }
  const auto& runs = collector.runs;
  const auto runs_of = [&](const char* name) {
    const auto it = runs.find(name);
    return it == runs.end() ? std::vector<benchmark::BenchmarkReporter::Run>{} : it->second;
  };
  nlohmann::ordered_json details = nlohmann::ordered_json::object();
  for (const BenchCase& c : cases) {
    std::vector<double> rate, cpu_rate;
    std::vector<long long> iterations;
    for (const auto& r : runs_of(c.name.c_str())) {
      rate.push_back(r.counters.at("items_per_second").value);
      const double items = r.counters.at("items_per_second").value * r.real_accumulated_time;
      cpu_rate.push_back(items / r.cpu_accumulated_time);
      iterations.push_back(static_cast<long long>(r.iterations));
    }
    if (rate.empty()) continue;  // only when interrupted
    details[c.name] = {{"unit", c.unit},
                       {"per_s_samples", rate},
                       {"per_s", Median(rate)},
                       {"cpu_per_s", Median(cpu_rate)},
                       {"iterations", iterations}};
  }
  const auto rate = [&](const char* name) {
    return details.contains(name) ? details[name]["per_s"].get<double>() : NAN;
  };
  for (const Case& c : kCases) report[c.key] = NumberOrNull(rate(c.name));
  const double bare = rate("bare_bullet");
  report["bullet_vs_bare_ratio"] = NumberOrNull(rate("bullet") / bare);
  report["rigid_vs_bare_ratio"] = NumberOrNull(rate("rigid") / bare);
  report["rigid_plant_only_vs_bare_ratio"] = NumberOrNull(rate("rigid_plant_only") / bare);
  report["bullet_plant_only_vs_bare_ratio"] = NumberOrNull(rate("bullet_plant_only") / bare);

  // Logging: the process CPU time a logged run adds to the same run unlogged, per number written, against
  // std::to_chars alone over the same numbers; both medians over repetitions, paired by repetition.
  const double numbers_per_run = static_cast<double>(setup.log_rows) * setup.log_columns;
  const double logging_ns = PairedMedian(
      runs_of("bullet_logged"), runs_of("bullet"),
      [&](const auto& l, const auto& u) { return 1e9 * (CpuPerIteration(l) - CpuPerIteration(u)) / numbers_per_run; });
  const double to_chars_ns =
      PairedMedian(runs_of("to_chars_floor"), runs_of("to_chars_floor"),
                   [&](const auto& f, const auto&) { return 1e9 * CpuPerIteration(f) / numbers_per_run; });
  report["logging_ns_per_number"] = NumberOrNull(logging_ns);
  report["to_chars_ns_per_number"] = NumberOrNull(to_chars_ns);
  report["logging_vs_to_chars_ratio"] = NumberOrNull(logging_ns / to_chars_ns);
  report["log_columns"] = setup.log_columns;
  report["log_rows"] = setup.log_rows;

  // Sweep: the wall time per case of a sweep of one-step cases at -j 1, less the one step (at the Bullet
  // loop's rate of the same repetition); and what a sweep costs once: a one-case sweep less its case.
  const auto step_s = [&](const auto& b) { return WallPerIteration(b) / static_cast<double>(setup.steps_per_run); };
  const auto case_s = [&](const auto& s, const auto& b) { return WallPerIteration(s) / setup.sweep_cases - step_s(b); };
  report["sweep_case_overhead_s"] = NumberOrNull(PairedMedian(runs_of("sweep_case"), runs_of("bullet"), case_s));
  report["sweep_cases"] = setup.sweep_cases;
  const auto fixed = runs_of("sweep_fixed");
  const auto sweeps = runs_of("sweep_case");
  const auto bullets = runs_of("bullet");
  std::vector<double> fixed_s;
  for (size_t i = 0; i < std::min({fixed.size(), sweeps.size(), bullets.size()}); ++i) {
    fixed_s.push_back(WallPerIteration(fixed[i]) - case_s(sweeps[i], bullets[i]) - step_s(bullets[i]));
  }
  report["sweep_fixed_s"] = NumberOrNull(fixed_s.empty() ? NAN : Median(fixed_s));
  report["render_fps"] = NumberOrNull(rate("render"));
  if (details.contains("render")) {
    details["render"]["width"] = kRenderWidth;
    details["render"]["height"] = kRenderHeight;
  }
  if (interrupted) report["interrupted"] = true;

  report["statistic"] = "median";
  report["repetitions"] = opt.repetitions;
  report["interleaved"] = true;
  report["min_time_s"] = opt.min_time_s;
  report["warmup_s"] = warmup_s;
  report["clock"] = "wall (logging: process CPU time)";
  report["scenario"] = "scenarios/paper/sine.yaml";
  report["controller"] = setup.controller;
  report["dt_s"] = setup.dt_s;
  report["steps_per_run"] = setup.steps_per_run;
  report["benchmarks"] = details;
  report["xquad_version"] = kVersion;
  report["build_type"] = XQUAD_BUILD_TYPE;
  report["compiler"] = __VERSION__;
  report["bullet_version"] = BulletVersion();
  report["bullet_double_precision"] = true;  // bullet_bare.cpp asserts sizeof(btScalar) == 8
  report["cpu_count"] = collector.cpu_count;
  report["cpu_mhz"] = collector.cpu_mhz;
  report["cpu_scaling"] = ScalingName(collector.scaling);
  report["load_avg"] = collector.load_avg;
  report["host"] = collector.host;
  report["date_utc"] = UtcNow();
  return report;
}

long long RunBenchCase(const std::string& name, long long iterations) {
  const TempDir temp;
  BenchSetup setup;
  const std::vector<BenchCase> cases = MakeBenchCases(temp.path.string(), nullptr, &setup);
  for (const BenchCase& c : cases) {
    if (c.name != name) continue;
    long long items = 0;
    for (long long i = 0; i < iterations; ++i) {
      if (c.before) c.before();  // counted here (a callgrind run counts everything), a few hundred instructions
      items += c.once();
    }
    return items;
  }
  std::string names;
  for (const BenchCase& c : cases) names += (names.empty() ? "" : ", ") + c.name;
  throw InputError(fmt::format("error: --case: '{}' is not a benchmark (one of: {})", name, names));
}

std::string BenchTable(const nlohmann::ordered_json& r) {
  std::string out = fmt::format(
      "xquad bench: the paper's sine case ({}, dt {} s, {} steps per run), median of {} interleaved repetitions\n\n",
      r["controller"].get<std::string>(), r["dt_s"].get<double>(), r["steps_per_run"].get<long long>(),
      r["repetitions"].get<int>());
  const auto num = [&](const char* key) { return r.contains(key) && r[key].is_number() ? r[key].get<double>() : NAN; };
  const double bare = num("bare_bullet_steps_per_s");
  out +=
      fmt::format("{:<18} {:>12} {:>10} {:>9} {:>14}\n", "benchmark", "steps/s", "us/step", "vs bare", "cpu steps/s");
  for (const Case& c : kCases) {
    const double v = num(c.key);
    const auto& d = r["benchmarks"];
    const double cpu = d.contains(c.name) ? d[c.name]["cpu_per_s"].get<double>() : NAN;
    out += fmt::format("{:<18} {:>12.0f} {:>10.3f} {:>9.3f} {:>14.0f}\n", c.name, v, 1e6 / v, v / bare, cpu);
  }
  out += fmt::format(
      "\nlogging, process CPU time per number written: {:.1f} ns; std::to_chars alone: {:.1f} ns (ratio {:.2f}; "
      "{} columns)\nsweep, time per case beyond its steps (-j 1): {:.3f} ms; once per sweep: {:.1f} ms\n",
      num("logging_ns_per_number"), num("to_chars_ns_per_number"), num("logging_vs_to_chars_ratio"),
      r["log_columns"].get<int>(), 1e3 * num("sweep_case_overhead_s"), 1e3 * num("sweep_fixed_s"));
  out += fmt::format("render_fps {:.1f}: frames of `xquad render` drawn per second at {}x{}, encoding excluded\n",
                     num("render_fps"), kRenderWidth, kRenderHeight);
  std::string load;
  for (const auto& l : r["load_avg"]) load += fmt::format("{}{:.2f}", load.empty() ? "" : " ", l.get<double>());
  const int bullet = r["bullet_version"].get<int>();
  out += fmt::format(
      "machine: {} CPUs at {:.0f} MHz (scaling {}), load average {}; {} build, xquad {}, "
      "Bullet {}.{:02d} double\n",
      r["cpu_count"].get<int>(), r["cpu_mhz"].get<double>(), r["cpu_scaling"].get<std::string>(),
      load.empty() ? "unknown" : load, r["build_type"].get<std::string>(), r["xquad_version"].get<std::string>(),
      bullet / 100, bullet % 100);
  return out;
}

int RunBench(const BenchOptions& opt, const std::atomic<int>* stop) {
  const nlohmann::ordered_json report = MeasureBench(opt, stop);
  if (report.contains("interrupted")) {
    std::fprintf(stderr, "bench: interrupted\n");
    return kBenchInterrupted;
  }
  if (opt.json) {
    std::fputs((report.dump(2) + "\n").c_str(), stdout);
  } else {
    std::fputs(BenchTable(report).c_str(), stdout);
  }
  return 0;  // exit code: ok
}

}  // namespace xquad
