#include "sim/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace xquad {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (int jobs : {1, 2, 7}) {
    for (int n : {0, 1, 100}) {
      const auto calls = std::make_unique<std::atomic<int>[]>(n + 1);  // +1: room for an out-of-range call
      std::atomic<int> total{0};
      ParallelFor(n, jobs, [&](int i) {
        ++total;
        if (i >= 0 && i < n)
          ++calls[i];
        else
          ++calls[n];
      });
      SCOPED_TRACE("jobs " + std::to_string(jobs) + ", n " + std::to_string(n));
      EXPECT_EQ(total.load(), n);
      for (int i = 0; i < n; ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i;
      EXPECT_EQ(calls[n].load(), 0) << "calls outside [0, n)";
    }
  }
}

TEST(ParallelFor, NonPositiveJobsRunsSerially) {
  for (int jobs : {0, -3}) {
    std::vector<int> order;  // unsynchronised: safe only on one thread
    ParallelFor(5, jobs, [&](int i) { order.push_back(i); });
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  }
}

TEST(ParallelFor, ResultsStoredByIndexDoNotDependOnJobs) {
  const int n = 100;
  std::vector<long long> want(n);
  for (int i = 0; i < n; ++i) want[i] = 3LL * i * i + 1;
  for (int jobs : {1, 2, 7}) {
    std::vector<long long> out(n, -1);
    ParallelFor(n, jobs, [&](int i) { out[i] = 3LL * i * i + 1; });
    EXPECT_EQ(out, want) << "jobs " << jobs;
  }
}

TEST(ParallelFor, RethrowsAnExceptionFromATask) {
  for (int jobs : {1, 2, 7}) {
    try {
      ParallelFor(100, jobs, [](int i) {
        if (i == 13) throw std::runtime_error("task 13 failed");
      });
      ADD_FAILURE() << "no exception, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 13 failed") << "jobs " << jobs;
    }
  }
}

TEST(ParallelFor, SerialRunStopsAtTheFirstException) {
  // One thread takes indices in order: 0..3 run, 3 throws, 4.. are skipped; the first error wins.
  std::vector<int> ran;
  try {
    ParallelFor(10, 1, [&](int i) {
      ran.push_back(i);
      if (i == 3 || i == 5) throw std::runtime_error("task " + std::to_string(i));
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 3");
  }
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace xquad
