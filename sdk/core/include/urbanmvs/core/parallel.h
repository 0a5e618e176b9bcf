// Thread-parallel loops for the CPU backends. Work is split into contiguous chunks; fn must be
// thread-safe.
#pragma once

#include <functional>

namespace urbanmvs {

// Threads used by ParallelFor: URBANMVS_NUM_THREADS if set, else
// std::thread::hardware_concurrency().
int DefaultNumThreads();

// Calls fn(i) for i in [begin, end) on up to num_threads threads (<= 0: DefaultNumThreads()).
void ParallelFor(int begin, int end, const std::function<void(int)>& fn, int num_threads = 0);

}  // namespace urbanmvs
