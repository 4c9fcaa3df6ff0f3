#pragma once
// A base policy as the rollout's lookahead uses it: controls for every agent of a state,
// no randomness, no allocation once warmed up. Each lookahead thread owns a clone.
#include <memory>

#include "model/planning_model.h"

namespace fleetplay {

class BaseHeuristic {
 public:
  virtual ~BaseHeuristic() = default;
  virtual void controls(const State& state, Control* out) = 0;
  virtual std::unique_ptr<BaseHeuristic> clone() const = 0;
};

// The greedy base policy (policy/greedy.h).
class GreedyHeuristic : public BaseHeuristic {
 public:
  explicit GreedyHeuristic(const StreetGraph& g) : g_(&g) {}
  void controls(const State& state, Control* out) override;
  std::unique_ptr<BaseHeuristic> clone() const override { return std::make_unique<GreedyHeuristic>(*this); }

 private:
  const StreetGraph* g_;
};

}  // namespace fleetplay
