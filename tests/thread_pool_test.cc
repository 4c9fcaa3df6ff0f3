#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "util/thread_pool.h"

namespace fleetplay {
namespace {

TEST(ThreadPool, RunsEveryWorkerOnce) {
  ThreadPool pool(3);
  std::atomic<int> mask{0};
  pool.run_on_all([&](int w) { mask |= 1 << w; });
  EXPECT_EQ(mask.load(), 0b111);
}

// A worker's exception used to escape its thread (std::terminate); the caller's left the
// workers reading a dead function. Both now reach the caller, after every worker is done.
TEST(ThreadPool, PassesAWorkersExceptionToTheCallerAndStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.run_on_all([](int w) {
                 if (w == 1) throw std::runtime_error("worker 1 failed");
               }),
               std::runtime_error);
  std::atomic<int> finished{0};
  EXPECT_THROW(pool.run_on_all([&](int w) {
                 if (w == 0) throw std::invalid_argument("caller failed");
                 ++finished;
               }),
               std::invalid_argument);
  EXPECT_EQ(finished.load(), 1);  // the worker ran to its end before the caller rethrew
  std::atomic<int> calls{0};
  pool.run_on_all([&](int) { ++calls; });
  EXPECT_EQ(calls.load(), 2);
}

}  // namespace
}  // namespace fleetplay
