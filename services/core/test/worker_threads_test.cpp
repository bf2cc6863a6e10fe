// WorkerThreads: every task runs exactly once, on a thread of the set, and run() returns after all.
#include "asymov/core/worker_threads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>

namespace asymov {
namespace {

TEST(WorkerThreads, RunsEveryTaskOnceAndReturnsWhenAllAreDone) {
  for (std::size_t threads : {1u, 2u, 4u}) {
    WorkerThreads pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int round = 0; round < 50; ++round) {  // the same threads serve many loops
      std::vector<std::atomic<int>> runs(257);
      std::vector<std::size_t> by(runs.size());
      pool.run(runs.size(), [&](std::size_t task, std::size_t thread) {
        runs[task].fetch_add(1);
        by[task] = thread;
      });
      for (std::size_t i = 0; i < runs.size(); ++i) {
        ASSERT_EQ(runs[i].load(), 1) << "task " << i << " with " << threads << " threads";
        ASSERT_LT(by[i], threads);
      }
    }
  }
}

TEST(WorkerThreads, NoTaskAndOneTaskRunOnTheCaller) {
  WorkerThreads pool(3);
  pool.run(0, [](std::size_t, std::size_t) { FAIL() << "no task to run"; });
  std::size_t thread = 99;
  pool.run(1, [&](std::size_t, std::size_t t) { thread = t; });
  EXPECT_EQ(thread, 0u);
}

}  // namespace
}  // namespace asymov
