#pragma once
// The cost rollout charges where its lookahead is truncated.
//  count: the paper's |r|, each outstanding request waits one more epoch.
//  queue: that, plus each outstanding request's wait for a taxi: oldest first, each by the
//    taxi free to reach it first (after its trip or street, then the shortest path), that taxi
//    then busy with the boarding and the trip. |r| is blind to a request no taxi reaches
//    within the lookahead; the queue sees it, and when requests outnumber the free taxis the
//    later ones wait for a trip to end instead of all counting on the same nearest taxi.
//  nearest: the same queue in the order a nearest-request dispatcher (greedy, the auction
//    when one taxi is free at a time) serves it: the taxi free first takes its nearest
//    waiting request. Where the queue is long (more requests than a lookahead serves) the
//    cost-to-go then follows the base policy the lookahead simulates, not first come first
//    served, which the base is not.
// With a maximum wait, a request no taxi reaches before it leaves costs the rest of its
// wait and the cost of leaving, and takes no taxi.
#include <cstdint>
#include <vector>

#include "model/planning_model.h"
#include "policy/rollout_options.h"

namespace fleetplay {

class TruncationCost {
 public:
  TruncationCost() = default;
  TruncationCost(const PlanningModel& model, TerminalCost kind) : model_(&model), kind_(kind) {}
  // In epochs of wait; allocation-free once its buffers have grown to the fleet.
  int64_t operator()(const State& st);

 private:
  const PlanningModel* model_ = nullptr;
  TerminalCost kind_ = TerminalCost::kCount;
  int64_t oldest_first(const State& st);
  int64_t nearest_first(const State& st);
  // The cost of request r reached by taxi `by` at `reach` epochs (kUnreachable: by none), which
  // is then busy with its trip.
  int64_t serve(const State& st, const Request& r, size_t by, int64_t reach);

  std::vector<int32_t> free_at_, free_node_;  // when and where each taxi is next free
  std::vector<char> waiting_;                 // nearest_first: not yet taken
};

}  // namespace fleetplay
