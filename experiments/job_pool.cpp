#include "experiments/job_pool.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace cohabit::experiments {

bool run_jobs(std::size_t count, int jobs, const std::function<bool(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto work = [&] {
    for (std::size_t i = next++; i < count && !stop; i = next++)
      if (!job(i)) stop = true;
  };
  const std::size_t threads =
      std::min(static_cast<std::size_t>(std::max(1, jobs)), std::max<std::size_t>(1, count));
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return !stop;
}

}  // namespace cohabit::experiments
