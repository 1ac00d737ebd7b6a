// The step loop must not allocate (issue 2; later issues measure its speed). This binary replaces the
// global operator new, and Bullet's own allocator hook, to count allocations: a run of 2N steps must
// allocate exactly as often as a run of N steps, so nothing allocates per step — set-up may.

#include <LinearMath/btAlignedAllocator.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "io/csv.h"
#include "sim/simulation.h"

namespace {
std::atomic<long long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {
void* CountingMalloc(size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n);
}
}  // namespace

namespace xquad {
namespace {

long long AllocationsOfARun(const std::string& scenario, double duration_s, bool log) {
  const Scenario s = LoadScenario(std::string(XQUAD_SOURCE_DIR) + "/scenarios/paper/" + scenario + ".yaml",
                                  {{"duration_s", std::to_string(duration_s)}});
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

TEST(StepLoop, LoggingAllocatesNothingPerStep) {
  btAlignedAllocSetCustom(CountingMalloc, std::free);
  EXPECT_EQ(AllocationsOfARun("sine", 1.0, true), AllocationsOfARun("sine", 2.0, true));
}

}  // namespace
}  // namespace xquad
