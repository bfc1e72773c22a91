#pragma once
#include <cstddef>
#include <functional>

namespace servo::runtime {

// Runs task(0) .. task(count - 1) on min(jobs, count) threads, each index once, taken in turn.
// A task writes only its own result, so the outcome does not depend on `jobs` or on the order
// in which tasks finish. The first exception a task throws is rethrown here, after every thread
// has ended. `on_progress(done, count)`, when given, is called on the calling thread a few times
// a second while tasks run, the last time with count of count.
void run_parallel_tasks(std::size_t count, unsigned jobs,
                        const std::function<void(std::size_t)>& task,
                        const std::function<void(std::size_t, std::size_t)>& on_progress = {});

}  // namespace servo::runtime
