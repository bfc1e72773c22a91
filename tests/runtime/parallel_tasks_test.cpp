// run_parallel_tasks: every index once, whatever the number of jobs; a task's exception reaches
// the caller after every thread has ended.
#include "runtime/parallel_tasks.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace servo::runtime {
namespace {

TEST(ParallelTasks, RunsEveryIndexOnceForAnyNumberOfJobs) {
  for (unsigned jobs : {0u, 1u, 2u, 3u, 16u}) {
    std::vector<std::atomic<int>> runs(7);
    run_parallel_tasks(runs.size(), jobs, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i)
      EXPECT_EQ(runs[i].load(), 1) << "index " << i << ", jobs " << jobs;
  }
}

TEST(ParallelTasks, NothingToRunCallsNothing) {
  bool called = false;
  run_parallel_tasks(0, 2, [&](std::size_t) { called = true; });
  EXPECT_FALSE(called);
}

TEST(ParallelTasks, AFailedTaskIsRethrownAfterTheOthersRan) {
  for (unsigned jobs : {1u, 2u}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(run_parallel_tasks(5, jobs,
                                    [&](std::size_t i) {
                                      ++ran;
                                      if (i == 1) throw std::runtime_error("task 1");
                                    }),
                 std::runtime_error)
        << "jobs " << jobs;
    EXPECT_EQ(ran.load(), 5) << "jobs " << jobs;
  }
}

TEST(ParallelTasks, ProgressEndsWithEveryTaskDone) {
  std::size_t last_done = 0, last_total = 0;
  run_parallel_tasks(
      4, 1, [](std::size_t) {},
      [&](std::size_t done, std::size_t total) {
        last_done = done;
        last_total = total;
      });
  EXPECT_EQ(last_done, 4u);
  EXPECT_EQ(last_total, 4u);
}

}  // namespace
}  // namespace servo::runtime
