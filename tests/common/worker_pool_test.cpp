// WorkerPool (common/worker_pool.hpp): every item runs once per call, on the workers it was
// given, call after call on the same threads; a body's exception reaches the caller and the
// pool stays usable.
#include "common/worker_pool.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace musco {
namespace {

TEST(WorkerPool, RunsEveryItemOnceCallAfterCall) {
  WorkerPool pool(3);
  EXPECT_EQ(pool.numWorkers(), 3);
  std::vector<int> hits(1000, 0);
  std::vector<int> workerOf(hits.size(), -1);
  for (int call = 0; call < 50; ++call) {
    auto body = [&](int item, int worker) {
      ++hits[item];  // each item is handed to one worker only
      workerOf[item] = worker;
    };
    pool.run(static_cast<int>(hits.size()), body);
  }
  for (int h : hits) EXPECT_EQ(h, 50);
  for (int w : workerOf) EXPECT_TRUE(w >= 0 && w < 3);
}

TEST(WorkerPool, RethrowsTheFirstFailureAndStaysUsable) {
  WorkerPool pool(2);
  auto failing = [](int item, int) {
    if (item == 7) throw std::runtime_error("item 7");
  };
  EXPECT_THROW(pool.run(100, failing), std::runtime_error);
  int count = 0;
  auto counting = [&](int, int) { ++count; };  // 1 item: runs inline, no race on count
  pool.run(1, counting);
  EXPECT_EQ(count, 1);
}

TEST(WorkerPool, OneWorkerRunsOnTheCaller) {
  WorkerPool pool(1);
  std::set<std::thread::id> threads;
  auto body = [&](int, int) { threads.insert(std::this_thread::get_id()); };
  pool.run(10, body);
  EXPECT_EQ(threads, std::set<std::thread::id>{std::this_thread::get_id()});
}

}  // namespace
}  // namespace musco
