// Running N independent jobs on up to J threads: the pool of `cohabit sweep` and `cohabit test`.
//
// Each job is an index 0..N-1 handed out in order from one counter, so with one thread they run
// in index order and with several each thread takes the next free index. A job returns false to
// stop the pool: no further index is handed out, the running ones finish. The jobs keep their own
// results (by index, or under their own lock): the pool knows nothing of them, so their order on
// output is the caller's and does not depend on the schedule.
#pragma once

#include <cstddef>
#include <functional>

namespace cohabit::experiments {

/// Runs `job(i)` for every i in [0, count) on min(jobs, count) threads (the calling thread is one
/// of them; jobs < 1 counts as 1) and returns when all have ended. Returns false when a job
/// stopped the pool. `job` must not throw.
bool run_jobs(std::size_t count, int jobs, const std::function<bool(std::size_t)>& job);

}  // namespace cohabit::experiments
