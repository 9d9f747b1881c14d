#pragma once
// Runs body(item, worker) for item = 0 … count−1 on `workers` std::threads (worker 0 is the
// calling thread). Items are handed out one at a time from an atomic counter, so uneven items
// balance; each worker owns its workspace, indexed by `worker`. The first exception thrown by
// any body is rethrown on the calling thread after every worker has stopped.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace musco {

/// Workers to use by default: the hardware threads, at least 1.
inline int defaultWorkerCount() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

template <class Body>
void parallelFor(int count, int workers, Body&& body) {
  workers = std::max(1, std::min(workers, count));
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto run = [&](int worker) {
    for (int item; (item = next.fetch_add(1)) < count;) {
      try {
        body(item, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(run, w);
  run(0);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace musco
