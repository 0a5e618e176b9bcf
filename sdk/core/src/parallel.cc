#include "urbanmvs/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace urbanmvs {

int DefaultNumThreads() {
  if (const char* env = std::getenv("URBANMVS_NUM_THREADS")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

void ParallelFor(int begin, int end, const std::function<void(int)>& fn, int num_threads) {
  if (end <= begin) return;
  if (num_threads <= 0) num_threads = DefaultNumThreads();
  num_threads = std::min(num_threads, end - begin);
  if (num_threads <= 1) {
    for (int i = begin; i < end; ++i) fn(i);
    return;
  }
  // Dynamic scheduling in small chunks: rows of an image differ in cost (borders, masks).
  std::atomic<int> next{begin};
  const int chunk = std::max(1, (end - begin) / (num_threads * 8));
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      for (;;) {
        const int start = next.fetch_add(chunk);
        if (start >= end) break;
        const int stop = std::min(end, start + chunk);
        for (int i = start; i < stop; ++i) fn(i);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = end;
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(num_threads - 1);
  for (int t = 1; t < num_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace urbanmvs
