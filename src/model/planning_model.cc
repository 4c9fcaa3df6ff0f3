#include "model/planning_model.h"

#include <algorithm>

namespace fleetplay {

int PlanningModel::pickup_index(const State& state, int node, int32_t request_id) {
  const auto& r = state.outstanding;
  for (size_t i = 0; i < r.size(); ++i)
    if (r[i].pickup == node && (request_id < 0 || r[i].id == request_id)) return static_cast<int>(i);
  return -1;
}

int PlanningModel::request_index(const State& state, int32_t id) {
  const auto& r = state.outstanding;
  for (size_t i = 0; i < r.size(); ++i)
    if (r[i].id == id) return static_cast<int>(i);
  return -1;
}

// Out of line: the lookahead's hottest loop (step) meets it only under auction.dispatch =
// committed, and inlined it cost every step 1.5% more instructions.
__attribute__((noinline)) int PlanningModel::dispatch(State& state, int l, int32_t request_id,
                                                             std::vector<PickupEvent>* pickups) const {
  const int i = request_index(state, request_id);
  if (i < 0) return 0;
  // Boarded after the drive there: it waits those epochs still (counted now, as the steps of
  // the drive would count it), and the taxi is busy until its dropoff.
  Agent& a = state.agents[l];
  const Request r = state.outstanding[i];
  state.outstanding.erase(state.outstanding.begin() + i);
  const int drive = graph_->distance(a.node, r.pickup);
  board(a, r, drive);
  if (pickups) pickups->push_back({l, r, drive});
  return drive;
}

int PlanningModel::step(State& state, const Control* controls, const Request* arrivals,
                        int num_arrivals, std::vector<PickupEvent>* pickups, std::vector<Request>* abandoned) const {
  const StreetGraph& g = *graph_;
  const int m = static_cast<int>(state.agents.size());
  // Without turns the hops bring a passenger's taxi to its dropoff in tau epochs; with turns
  // they may not have: the trip still ends there, as planned.
  // The street a taxi came by is read only where turns are (may_take): elsewhere the
  // lookahead's hottest loop need not search it out of the adjacency.
  const bool streets = g.streets_matter();
  // The abandonments' cost (below), and the epochs the dispatched requests wait on (kDispatch).
  int penalty = 0;
  bool dispatching = false;
  for (int l = 0; l < m; ++l) {
    Agent& a = state.agents[l];
    if (a.tau > 0) {
      carry(a, streets);
      continue;
    }
    if (a.transit > 0) {  // empty, still on an edge
      --a.transit;
      continue;
    }
    const Control& c = controls[l];
    if (c.type == ControlType::kMove) {
      move(a, c.target);
    } else if (c.type != ControlType::kStay) {  // a stay, the commonest, tested as before
      if (c.type == ControlType::kPickup) {
        const int i = pickup_index(state, a.node, c.target);
        if (i >= 0) {
          const Request r = state.outstanding[i];
          state.outstanding.erase(state.outstanding.begin() + i);
          board(a, r);
          if (pickups) pickups->push_back({l, r});
        }
      } else {
        // Carried out after this loop (a call in it cost every lookahead step 1%): marked
        // until then, as no free agent's tau is negative.
        a.tau = -1;
        dispatching = true;
      }
    }
  }
  // Dispatches after the boardings at the agents' own junctions (illegal_controls counts in
  // the same order).
  if (dispatching)
    for (int l = 0; l < m; ++l)
      if (state.agents[l].tau < 0) {
        state.agents[l].tau = 0;
        penalty += dispatch(state, l, controls[l].target, pickups);
      }
  add_arrivals(state, arrivals, num_arrivals);
  ++state.time;
  if (abandonment_.on()) {
    size_t kept = 0;
    for (size_t i = 0; i < state.outstanding.size(); ++i) {
      const Request& r = state.outstanding[i];
      if (state.time - r.arrival > abandonment_.max_wait) {
        if (abandoned) abandoned->push_back(r);
        penalty += abandonment_.cost;
      } else {
        state.outstanding[kept++] = r;
      }
    }
    state.outstanding.resize(kept);
  }
  return static_cast<int>(state.outstanding.size()) + penalty;
}

void PlanningModel::set_ride_delta(int32_t id, int32_t delta) {
  if (id < 0) return;
  if (static_cast<size_t>(id) >= ride_delta_.size()) ride_delta_.resize(static_cast<size_t>(id) + 1, 0);
  ride_delta_[id] = delta;
}

bool PlanningModel::is_legal(const State& state, int l, const Control& c) const {
  const Agent& a = state.agents[l];
  if (!a.available()) return c.type == ControlType::kStay;
  switch (c.type) {
    case ControlType::kStay:
      return true;
    case ControlType::kMove:
      for (int k = 0; k < graph_->out_degree(a.node); ++k)
        if (graph_->neighbour(a.node, k) == c.target) return graph_->may_take(a.street, a.node, k);
      return false;
    case ControlType::kPickup:
      return pickup_index(state, a.node, c.target) >= 0;
    case ControlType::kDispatch:
      return request_index(state, c.target) >= 0;
  }
  return false;
}

int PlanningModel::illegal_controls(const State& state, const Controls& controls) const {
  State left;  // the requests still waiting as the agents board in order, as step() does
  left.outstanding = state.outstanding;
  int illegal = 0;
  // As step() carries them out: moves and boardings in the agents' order, then dispatches.
  for (const ControlType pass : {ControlType::kPickup, ControlType::kDispatch})
    for (size_t l = 0; l < state.agents.size() && l < controls.size(); ++l) {
      const Agent& a = state.agents[l];
      if (!a.available()) continue;
      const Control& c = controls[l];
      if (pass == ControlType::kPickup && c.type == ControlType::kMove && !is_legal(state, static_cast<int>(l), c))
        ++illegal;
      if (c.type == pass) {
        const int i = pass == ControlType::kPickup ? pickup_index(left, a.node, c.target) : request_index(left, c.target);
        if (i < 0) ++illegal;
        else left.outstanding.erase(left.outstanding.begin() + i);
      }
    }
  return illegal;
}

void PlanningModel::legal_controls(const State& state, int l, bool pickup_allowed,
                                   Controls& out) const {
  out.clear();
  const Agent& a = state.agents[l];
  if (!a.available()) {
    out.push_back(Control::stay());
    return;
  }
  if (pickup_allowed && pickup_index(state, a.node, -1) >= 0) out.push_back(Control::pickup());
  out.push_back(Control::stay());
  for (int k = 0; k < graph_->out_degree(a.node); ++k)
    if (graph_->may_take(a.street, a.node, k)) out.push_back(Control::move(graph_->neighbour(a.node, k)));
}

State initial_state(const std::vector<int32_t>& nodes) {
  State s;
  for (int32_t v : nodes) {
    Agent a;
    a.node = v;
    s.agents.push_back(a);
  }
  return s;
}

}  // namespace fleetplay
