#include "runtime/parallel_tasks.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace servo::runtime {

void run_parallel_tasks(std::size_t count, unsigned jobs,
                        const std::function<void(std::size_t)>& task,
                        const std::function<void(std::size_t, std::size_t)>& on_progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
      ++finished;
    }
  };
  const unsigned n = static_cast<unsigned>(
      std::max<std::size_t>(1, std::min<std::size_t>(std::max(1u, jobs), count)));
  if (n == 1 && !on_progress) {
    worker();  // one job and no progress to show: on this thread, as a plain loop
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < n; ++t) pool.emplace_back(worker);
    if (on_progress) {
      // A few times a second; the last report is count of count.
      for (;;) {
        const std::size_t done = finished.load();
        on_progress(done, count);
        if (done == count) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    for (std::thread& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace servo::runtime
