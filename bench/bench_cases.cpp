#include "bench/bench_cases.h"

#include <charconv>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "config/data_dir.h"
#include "io/csv.h"
#include "plant/bullet_bare.h"
#include "scenario/scenario.h"
#include "sim/disturb.h"
#include "sim/simulation.h"
#include "sweep/sweep.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

// Cases of the sweep that measures what a case costs beyond its steps: each runs one step. Enough that what the
// sweep costs once (its result folder synced to the disk and swapped in, a few ms on a busy disk) weighs little.
constexpr int kSweepCases = 1000;

void ThrowIfStopped(const std::atomic<int>* stop) {
  if (stop != nullptr && stop->load() != 0) throw std::runtime_error("interrupted");
}

// One full run (Simulate), logged to `csv_path` unless it is empty; returns its steps.
long long RunOnce(const Scenario& s, const std::string& csv_path, const std::atomic<int>* stop) {
  RunResult r;
  if (csv_path.empty()) {
    r = Simulate(s, nullptr, stop);
  } else {
    CsvWriter csv(csv_path);
    r = Simulate(s, &csv, stop);
    csv.Close();
  }
  if (r.status != RunStatus::kOk) throw std::runtime_error(r.message);
  return r.steps;
}

// The input of the bare loop: hover thrust, and the disturbance at its amplitude (the first entry's force as the
// step loop applies it at t = 1/(4f)).
PlantInput HoverWithDisturbance(const Scenario& s) {
  PlantInput in;
  in.w_radps = RotorSpeeds(RotorCount(s.model), HoverSpeedRadps(s.model));
  Disturbances dist(s);
  std::vector<double> channels(dist.channel_names().size());
  const RigidState level;
  dist.Apply({0.25 / 0.4, s.physics.dt_s, &level, Eigen::Matrix3d::Identity()}, &in.loads, channels.data());
  return in;
}

// A plant's Step alone, `n` times under a constant input, from rest.
long long PlantOnly(const Scenario& s, const PlantInput& in, long long n) {
  const std::unique_ptr<Plant> plant = MakePlant(s.physics.plant, PlantAirframe(s), s.physics.translation);
  plant->Reset(RigidState{});
  for (long long k = 0; k < n; ++k) plant->Step(in, s.physics.dt_s);
  if (!plant->state().w_WB_B.allFinite()) throw std::runtime_error("the plant's state is not finite");
  return n;
}

// Keeps every logged value of a run, for the formatting floor.
class ValueStore final : public LogSink {
 public:
  void Begin(const std::vector<std::string>& columns) override { columns_ = static_cast<int>(columns.size()); }
  void Write(const LogRow& row) override { values.insert(values.end(), row.values, row.values + row.count); }
  int columns() const { return columns_; }
  std::vector<double> values;

 private:
  int columns_ = 0;
};

// The least formatting can cost: std::to_chars, shortest round trip, of every value into one reused row buffer.
long long ToCharsFloor(const std::vector<double>& values, int columns) {
  char row[64 * 32];
  size_t checksum = 0;
  for (size_t i = 0; i < values.size(); i += static_cast<size_t>(columns)) {
    char* p = row;
    for (int j = 0; j < columns; ++j) p = std::to_chars(p, row + sizeof row, values[i + static_cast<size_t>(j)]).ptr;
    checksum += static_cast<size_t>(p - row);
  }
  if (checksum == 0) throw std::runtime_error("nothing formatted");
  return static_cast<long long>(values.size());
}

}  // namespace

std::vector<BenchCase> MakeBenchCases(const std::string& temp_dir, const std::atomic<int>* stop, BenchSetup* setup) {
  const std::string path = (fs::path(DataDir()) / "scenarios" / "paper" / "sine.yaml").string();
  const auto on = [&](const char* plant) { return LoadScenario(path, {{"physics.plant", plant}}); };
  const Scenario bullet = on("bullet"), rigid = on("rigid"), paper = on("paper");
  const Scenario logged = LoadScenario(path, {{"physics.plant", "bullet"}, {"output.log_every", "1"}});
  const std::string csv_path = (fs::path(temp_dir) / "timeseries.csv").string();
  const long long n = StepCount(bullet);
  const auto in = std::make_shared<const PlantInput>(HoverWithDisturbance(bullet));

  // The values the logged run writes, to format them again without the step loop.
  auto store = std::make_shared<ValueStore>();
  // Set-up, not measuring: a stop request ends the first iteration instead.
  if (Simulate(logged, store.get()).status != RunStatus::kOk) throw std::runtime_error("logged run failed");
  setup->controller = ScenarioToJson(bullet)["controller"]["type"].get<std::string>();
  setup->dt_s = bullet.physics.dt_s;
  setup->steps_per_run = n;
  setup->log_columns = store->columns();
  setup->log_rows = static_cast<long long>(store->values.size()) / std::max(store->columns(), 1);
  setup->sweep_cases = kSweepCases;

  // A sweep of one-step cases: all of a case's time but one step is what the sweep adds; and the same sweep of one
  // case, for what a sweep costs once.
  const auto one_step_sweep = [&](int cases) {
    auto sweep = std::make_shared<Sweep>();
    sweep->name = "bench_case_overhead";
    sweep->base_path = path;
    sweep->set = {{"duration_s", "0.001", "bench"}};
    GridAxis kp{"controller.roll.kp", {}, {}};
    for (int i = 0; i < cases; ++i) kp.values.push_back(std::to_string(0.05 + 0.0001 * i));
    sweep->grid = {kp};
    return std::shared_ptr<const Sweep>(std::move(sweep));
  };
  SweepOptions sweep_opt;
  sweep_opt.out_dir = (fs::path(temp_dir) / "sweep").string();
  sweep_opt.progress = false;
  sweep_opt.figures = false;
  const auto run_sweep = [stop, sweep_opt](std::shared_ptr<const Sweep> sweep) {
    return [stop, sweep_opt, sweep = std::move(sweep)] {
      const SweepSummary r = RunSweep(*sweep, sweep_opt, stop);
      if (r.interrupted) throw std::runtime_error("interrupted");
      return r.cases;
    };
  };

  const auto run = [stop](Scenario s, std::string csv) {
    return [stop, s = std::move(s), csv = std::move(csv)] { return RunOnce(s, csv, stop); };
  };
  return {
      {"bullet", "steps", run(bullet, "")},
      {"rigid", "steps", run(rigid, "")},
      {"paper", "steps", run(paper, "")},
      // Each iteration writes a new file, as a run writes into a fresh staging folder: rewriting the same file
      // would add ext4's flush of a truncated file at its close (about 0.5 ms per run), which no run pays.
      {"bullet_logged", "steps", run(logged, csv_path),
       [csv_path] {
         std::error_code ignored;
         fs::remove(csv_path, ignored);
       }},
      {"bare_bullet", "steps",
       [stop, bullet, in, n] {
         ThrowIfStopped(stop);
         const RigidState x = RunBareBulletSteps(bullet.model, *in, bullet.physics.dt_s, n);
         if (!x.w_WB_B.allFinite()) throw std::runtime_error("the bare loop's state is not finite");
         return n;
       }},
      {"rigid_plant_only", "steps",
       [stop, rigid, in, n] {
         ThrowIfStopped(stop);
         return PlantOnly(rigid, *in, n);
       }},
      {"bullet_plant_only", "steps",
       [stop, bullet, in, n] {
         ThrowIfStopped(stop);
         return PlantOnly(bullet, *in, n);
       }},
      {"to_chars_floor", "numbers",
       [stop, store] {
         ThrowIfStopped(stop);
         return ToCharsFloor(store->values, store->columns());
       }},
      {"sweep_case", "cases", run_sweep(one_step_sweep(kSweepCases))},
      {"sweep_fixed", "cases", run_sweep(one_step_sweep(1))},
  };
}

}  // namespace xquad
