#pragma once
// A fixed set of threads that run body(item, worker) for item = 0 … count−1, as parallelFor
// (common/parallel_for.hpp) does, but started once: parallelFor creates its threads on every
// call, and the transcription runs inside Ipopt's callbacks, where nothing may allocate. The
// caller is worker 0; items come from an atomic counter; the first exception thrown by a body
// is rethrown on the caller after every worker has finished the call. One run at a time: a
// second caller waits for the first.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace musco {

class WorkerPool {
 public:
  /// `workers` ≥ 1 (1: no thread is started and run() calls body inline).
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int numWorkers() const { return static_cast<int>(threads_.size()) + 1; }

  template <class Body>
  void run(int count, Body& body) {
    if (threads_.empty() || count <= 1) {
      for (int item = 0; item < count; ++item) body(item, 0);
      return;
    }
    // A function pointer and a context, not a std::function: no allocation per call.
    runErased(count, &body, [](void* context, int item, int worker) {
      (*static_cast<Body*>(context))(item, worker);
    });
  }

 private:
  using Call = void (*)(void*, int, int);
  void runErased(int count, void* context, Call call);
  void work(int worker);
  void drain(int worker);

  std::vector<std::thread> threads_;
  std::mutex runMutex_;  // one run() at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  long generation_ = 0;  // incremented per run: wakes the workers
  int busy_ = 0;         // workers still inside the current run
  bool stop_ = false;
  int count_ = 0;
  void* context_ = nullptr;
  Call call_ = nullptr;
  std::atomic<int> next_{0};
  std::exception_ptr failure_;
};

}  // namespace musco
