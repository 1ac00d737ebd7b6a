// The step loop must not allocate (its speed is measured by xquad bench). This binary replaces the
// global operator new, and Bullet's own allocator hook, to count allocations: a run of 2N steps must
// allocate exactly as often as a run of N steps, so nothing allocates per step — set-up may.

// This file replaces the global operator new with malloc on purpose, so GCC's new/free pairing check does not
// apply.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <LinearMath/btAlignedAllocator.h>
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "io/csv.h"
#include "sim/simulation.h"

namespace {
std::atomic<long long> g_allocations{0};
// Live and peak bytes requested through operator new; each block carries its size in a 16-byte header (the
// requested size, not malloc's chunk size, which depends on the free lists and would make the peak flaky).
std::atomic<long long> g_live_bytes{0}, g_peak_bytes{0};
constexpr std::size_t kHeader = 16;
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* raw = std::malloc(n + kHeader);
  if (raw == nullptr) throw std::bad_alloc();
  *static_cast<std::size_t*>(raw) = n;
  const long long live = g_live_bytes.fetch_add(static_cast<long long>(n)) + static_cast<long long>(n);
  long long peak = g_peak_bytes.load();
  while (live > peak && !g_peak_bytes.compare_exchange_weak(peak, live)) {
  }
  return static_cast<char*>(raw) + kHeader;
}
void operator delete(void* p) noexcept {
  if (p == nullptr) return;
  void* raw = static_cast<char*>(p) - kHeader;
  g_live_bytes.fetch_sub(static_cast<long long>(*static_cast<std::size_t*>(raw)));
  std::free(raw);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {
void* CountingMalloc(size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n);
}
}  // namespace

namespace xquad {
namespace {

// Allocations of a run after a first one on this thread: a thread's first Bullet world also builds the collision
// dispatcher that the thread keeps for its next worlds (set-up, but once per thread, not per run).
long long AllocationsOfARun(const std::string& scenario, double duration_s, bool log, std::vector<Override> sets = {}) {
  sets.push_back({"duration_s", std::to_string(duration_s)});
  const Scenario s = LoadScenario(std::string(XQUAD_SOURCE_DIR) + "/scenarios/paper/" + scenario + ".yaml", sets);
  Simulate(s, nullptr);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("xquad_alloc_test_" + std::to_string(::getpid()) + ".csv")).string();
  CsvWriter csv(path);
  const long long before = g_allocations.load();
  Simulate(s, log ? &csv : nullptr);
  const long long count = g_allocations.load() - before;
  csv.Close();
  std::filesystem::remove(path);
  return count;
}

TEST(StepLoop, CounterSeesAllocations) {
  btAlignedAllocSetCustom(CountingMalloc, std::free);
  const long long before = g_allocations.load();
  int* volatile q = new int(1);  // volatile: a new/delete pair may otherwise be elided
  delete q;
  void* p = btAlignedAlloc(64, 16);
  btAlignedFree(p);
  EXPECT_EQ(g_allocations.load() - before, 2);
}

TEST(StepLoop, AllocatesNothingPerStep) {
  btAlignedAllocSetCustom(CountingMalloc, std::free);
  for (const char* name : {"sine", "square"}) {
    EXPECT_EQ(AllocationsOfARun(name, 1.0, false), AllocationsOfARun(name, 2.0, false)) << name;
  }
}

// The newer rows and stages: the delay's ring buffer, INDI, PID, the position loop, plant_scale.
TEST(StepLoop, DelayAndNewControllersAllocateNothingPerStep) {
  btAlignedAllocSetCustom(CountingMalloc, std::free);
  const std::vector<std::vector<Override>> cases = {
      {{"controller.delay_s", "0.05"}, {"plant_scale.inertia", "1.2"}},
      {{"controller.type", "indi"}},
      {{"controller.type", "pid"}},
      {{"controller.type", "position"}, {"physics.translation", "free"}, {"controller.inner.type", "indi"}},
      {{"controller.type", "pd_afc"}, {"controller.afc.form", "paper"}},
      {{"controller.type", "pd_afc"}, {"controller.afc.form", "torque"}, {"model.layout", "hex6"}},
      {{"disturbance", "null"},
       {"disturbances",
        "[{type: torque, waveform: sine, amplitude_Nm: 0.01}, {type: point_force, waveform: square}, "
        "{type: wind, mean_mps: [1, 2, 0], turbulence: {severity: light, altitude_m: 10}, gust: {amplitude_mps: 2, "
        "length_m: 5, start_s: 0.2}}]"},
       {"model", "tamami2014_aero.yaml"},
       {"reference.steps", "[{t_s: 0.5, axis: roll, value_rad: 0.1}]"},
       {"reference.sines", "[{axis: yaw, amplitude_rad: 0.1, frequency_Hz: 1}]"}}};
  for (const auto& sets : cases) {
    EXPECT_EQ(AllocationsOfARun("sine", 1.0, false, sets), AllocationsOfARun("sine", 2.0, false, sets))
        << sets.front().key_path << "=" << sets.front().yaml_value;
  }
}

TEST(StepLoop, LoggingAllocatesNothingPerStep) {
  btAlignedAllocSetCustom(CountingMalloc, std::free);
  EXPECT_EQ(AllocationsOfARun("sine", 1.0, true), AllocationsOfARun("sine", 2.0, true));
}

// Memory does not grow with the run's length: the metrics keep a bounded block of samples in memory and spill
// the rest to a temporary file, so a run of 100 s and one of 300 s (both past the in-memory block of 65536
// samples) reach the same peak of live heap bytes.
TEST(StepLoop, MemoryIsBoundedWhateverTheDuration) {
  auto peak_of = [](double duration_s) {
    const Scenario s = LoadScenario(std::string(XQUAD_SOURCE_DIR) + "/scenarios/paper/sine.yaml",
                                    {{"duration_s", std::to_string(duration_s)}, {"physics.plant", "rigid"}});
    const long long base = g_live_bytes.load();
    g_peak_bytes.store(base);
    const RunResult r = Simulate(s, nullptr);
    EXPECT_EQ(r.status, RunStatus::kOk);
    return g_peak_bytes.load() - base;
  };
  peak_of(1.0);  // first run of the process: one-time allocations (registries, statics) out of the way
  const long long short_run = peak_of(100.0);
  const long long long_run = peak_of(300.0);
  EXPECT_EQ(short_run, long_run);
  EXPECT_LT(long_run, 8 << 20);  // 3 axes × (64 Ki samples + a 1 s ring) × 8 B ≈ 1.6 MB, with room
}

}  // namespace
}  // namespace xquad
