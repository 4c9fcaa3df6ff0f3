// The planning model's step is the hot path of every lookahead: once a state's vectors have
// grown to their working size, stepping it (with the greedy base policy deciding) must not
// touch the heap. Counted by replacing the global operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "model/arrivals.h"
#include "policy/greedy.h"
#include "test_support.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fleetplay {
namespace {

TEST(Allocation, StepAndGreedyDoNotAllocateOnceWarm) {
  const StreetGraph g = testing::grid_graph(6, 7);
  const PlanningModel model(g);
  const DemandModel demand = synthetic_demand(g, 120, 60, 6, "busy");  // 2 requests a minute
  Rng rng(5);
  std::vector<std::vector<Request>> arrivals(2000);
  for (auto& a : arrivals) {
    a.reserve(8);
    sample_arrivals(demand, rng, a);
  }
  State root = initial_state({0, 20, 41});
  root.outstanding.reserve(1024);
  State s;
  s.agents.reserve(8);
  s.outstanding.reserve(1024);
  Controls u(3);
  s = root;
  for (int k = 0; k < 200; ++k) {  // warm up
    GreedyPolicy::decide_all(g, s, u.data());
    model.step(s, u.data(), arrivals[k].data(), static_cast<int>(arrivals[k].size()));
  }
  g_allocations = 0;
  g_counting = true;
  for (int k = 200; k < 2000; ++k) {
    if (k % 100 == 0) s = root;  // copy-assign into warm vectors, as the rollout does
    GreedyPolicy::decide_all(g, s, u.data());
    model.step(s, u.data(), arrivals[k].data(), static_cast<int>(arrivals[k].size()));
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(s.time, 0);
}

}  // namespace
}  // namespace fleetplay
