#include "learn/city_features.h"

#include <algorithm>
#include <cmath>

#include "demand/demand_model.h"
#include "graph/street_graph.h"
#include "model/planning_model.h"

namespace fleetplay {
namespace {

constexpr float kFar = 6.0f;  // 60 minutes: "none" and "far" alike
constexpr int kSigma3 = 0, kSigma10 = 1, kSigma5 = 2;
constexpr double kSigmaMin[3] = {3.0, 10.0, 5.0};

}  // namespace

CityFeatures::CityFeatures(const StreetGraph& g, const DemandModel& demand, double epoch_s, int hops)
    : g_(&g), hops_(hops), epoch_min_(epoch_s / 60.0) {
  const int n = g.num_nodes();
  const double per_hour = demand.requests_per_hour();
  pickups_h_.resize(n);
  dropoffs_h_.resize(n);
  for (int v = 0; v < n; ++v) {
    pickups_h_[v] = static_cast<float>(per_hour * (v < demand.pickup.size() ? demand.pickup.probability(v) : 0.0));
    dropoffs_h_[v] = static_cast<float>(per_hour * (v < demand.dropoff.size() ? demand.dropoff.probability(v) : 0.0));
    log_pickups_h_.push_back(std::log1p(pickups_h_[v]));
    log_dropoffs_h_.push_back(std::log1p(dropoffs_h_[v]));
  }
  for (int s = 0; s < 3; ++s) {
    // Up to where the decay is below 1e-4 (it is 0 beyond).
    const int last = static_cast<int>(std::ceil(kSigmaMin[s] * 9.3 / epoch_min_));
    decay_[s].resize(last + 1);
    for (int d = 0; d <= last; ++d) decay_[s][d] = static_cast<float>(std::exp(-d * epoch_min_ / kSigmaMin[s]));
  }
  for (int k = 0; k < 2; ++k) {
    demand_near_[k].resize(n);
    for (int v = 0; v < n; ++v) {
      const int32_t* row = g.distance_row(v);
      double sum = 0;
      for (int u = 0; u < n; ++u) sum += pickups_h_[u] * decay(row[u], k == 0 ? kSigma3 : kSigma10);
      demand_near_[k][v] = static_cast<float>(std::log1p(sum));
    }
  }
  // Undirected adjacency: out- and in-neighbours, each once.
  std::vector<std::vector<int32_t>> both(n);
  for (int i = 0; i < n; ++i)
    for (const int32_t* j = g.neighbours_begin(i); j != g.neighbours_end(i); ++j) {
      both[i].push_back(*j);
      both[*j].push_back(i);
    }
  und_offset_.assign(1, 0);
  for (auto& b : both) {
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    und_.insert(und_.end(), b.begin(), b.end());
    und_offset_.push_back(static_cast<int32_t>(und_.size()));
  }
  local_.assign(n, -1);
}

float CityFeatures::minutes10(int32_t epochs) const {
  return std::min(kFar, static_cast<float>(epochs * epoch_min_ / 10.0));
}

void CityFeatures::compute(const State& x, int l, const Control* context, CityInput& out) {
  const StreetGraph& g = *g_;
  const Agent& me = x.agents[l];
  const int32_t s = me.node;
  const int m = static_cast<int>(x.agents.size());

  // The ego network: breadth first from s, `hops` deep, streets both ways.
  out.junction.clear();
  out.junction.push_back(s);
  local_[s] = 0;
  size_t level_begin = 0;
  out.level_end.assign(1, 1);
  for (int h = 0; h < hops_; ++h) {
    const size_t level_end = out.junction.size();
    for (size_t i = level_begin; i < level_end; ++i) {
      const int32_t v = out.junction[i];
      for (int k = und_offset_[v]; k < und_offset_[v + 1]; ++k)
        if (local_[und_[k]] < 0) {
          local_[und_[k]] = static_cast<int32_t>(out.junction.size());
          out.junction.push_back(und_[k]);
        }
    }
    level_begin = level_end;
    out.level_end.push_back(static_cast<int32_t>(out.junction.size()));
  }
  const int nodes = static_cast<int>(out.junction.size());
  out.nodes = nodes;
  out.nb_offset.assign(1, 0);
  out.nb.clear();
  for (int i = 0; i < nodes; ++i) {
    const int32_t v = out.junction[i];
    for (int k = und_offset_[v]; k < und_offset_[v + 1]; ++k)
      if (local_[und_[k]] >= 0) out.nb.push_back(local_[und_[k]]);
    out.nb_offset.push_back(static_cast<int32_t>(out.nb.size()));
  }

  // Candidates: stay, then the moves SUMO lets it drive.
  out.candidate.assign(1, 0);
  out.candidate_x.assign({1.0f, 0.0f});
  for (int k = 0; k < g.out_degree(s); ++k) {
    if (!g.may_take(me.street, s, k)) continue;
    out.candidate.push_back(local_[g.neighbour(s, k)]);
    out.candidate_x.push_back(0.0f);
    out.candidate_x.push_back(minutes10(g.edge(g.neighbour_edge(s, k)).epochs));
  }
  out.can_board = PlanningModel::can_board(x, l, context);

  // Requests other agents' controls board now are not waiting for this one.
  const int R = static_cast<int>(x.outstanding.size());
  claimed_.assign(R, 0);
  for (int j = 0; j < m; ++j) {
    if (j == l || !x.agents[j].available() || context[j].type != ControlType::kPickup) continue;
    for (int r = 0; r < R; ++r) {
      const Request& q = x.outstanding[r];
      if (claimed_[r] || q.pickup != x.agents[j].node) continue;
      if (context[j].target >= 0 && q.id != context[j].target) continue;
      claimed_[r] = 1;
      break;
    }
  }
  waiting_.clear();
  for (int r = 0; r < R; ++r)
    if (!claimed_[r]) waiting_.push_back(r);
  free_at_.clear();
  free_to_.clear();
  busy_at_.clear();
  busy_epochs_.clear();
  for (int j = 0; j < m; ++j) {
    if (j == l) continue;
    const Agent& a = x.agents[j];
    if (a.available()) {
      free_at_.push_back(a.node);
      free_to_.push_back(context[j].type == ControlType::kMove ? context[j].target : a.node);
    } else if (a.tau > 0) {
      busy_at_.push_back(a.dropoff);
      busy_epochs_.push_back(a.tau);
    } else {
      busy_at_.push_back(a.node);
      busy_epochs_.push_back(a.transit);
    }
  }
  // The requests this agent reaches no later than every other free agent.
  queue_.clear();
  for (const int r : waiting_) {
    const int32_t p = x.outstanding[r].pickup;
    const int32_t mine = g.distance(s, p);
    bool first = true;
    for (const int32_t f : free_at_)
      if (g.distance(f, p) < mine) {
        first = false;
        break;
      }
    if (first) queue_.push_back(p);
  }
  // Features 5 and 6 by one pass over the agents (the ego network's junctions are marked).
  free_here_.assign(nodes, 0);
  heading_.assign(nodes, 0);
  for (int j = 0; j < m; ++j) {
    if (j == l || !x.agents[j].available()) continue;
    const Control& c = context[j];
    const int32_t here = local_[x.agents[j].node];
    if (here >= 0) ++free_here_[here];
    const int32_t to = c.type == ControlType::kMove ? local_[c.target] : c.type == ControlType::kPickup ? here : -1;
    if (to >= 0) ++heading_[to];
  }
  const float whole[3] = {static_cast<float>(std::log1p(waiting_.size())),
                          static_cast<float>(std::log1p(free_at_.size() + 1)),
                          static_cast<float>(std::log1p(queue_.size()))};

  out.x.assign(static_cast<size_t>(nodes) * kCityChannels, 0.0f);
  for (int i = 0; i < nodes; ++i) {
    const int32_t v = out.junction[i];
    float* f = out.x.data() + static_cast<size_t>(i) * kCityChannels;
    const int32_t* row = g.distance_row(v);
    f[0] = v == s ? 1.0f : 0.0f;
    f[1] = minutes10(g.distance(s, v));
    f[2] = minutes10(row[s]);
    int here = 0;
    double age_here = 0;
    float near3 = 0, near10 = 0, aged = 0;
    int32_t nearest = StreetGraph::kUnreachable, nearest_mine = StreetGraph::kUnreachable;
    for (const int r : waiting_) {
      const Request& q = x.outstanding[r];
      const int32_t d = row[q.pickup];
      const double age = (x.time - q.arrival) * epoch_min_ / 10.0;
      if (q.pickup == v) ++here, age_here += age;
      near3 += decay(d, kSigma3);
      const float d10 = decay(d, kSigma10);
      near10 += d10;
      aged += static_cast<float>(age) * d10;
      nearest = std::min(nearest, d);
    }
    for (const int32_t p : queue_) nearest_mine = std::min(nearest_mine, row[p]);
    f[3] = static_cast<float>(std::log1p(here));
    f[4] = here ? static_cast<float>(age_here / here) : 0.0f;
    float free3 = 0, free10 = 0;
    for (const int32_t to : free_to_) {
      const int32_t d = g.distance(to, v);
      free3 += decay(d, kSigma3);
      free10 += decay(d, kSigma10);
    }
    float busy_here = 0, busy_near = 0;
    for (size_t k = 0; k < busy_at_.size(); ++k) {
      if (busy_at_[k] == v) busy_here += decay(busy_epochs_[k], kSigma5);
      busy_near += decay(busy_epochs_[k] + g.distance(busy_at_[k], v), kSigma10);
    }
    f[5] = static_cast<float>(free_here_[i]);
    f[6] = static_cast<float>(heading_[i]);
    f[7] = busy_here;
    f[8] = log_pickups_h_[v];
    f[9] = log_dropoffs_h_[v];
    f[10] = near3;
    f[11] = near10;
    f[12] = free3;
    f[13] = free10;
    f[14] = demand_near_[0][v];
    f[15] = demand_near_[1][v];
    f[16] = nearest == StreetGraph::kUnreachable ? kFar : minutes10(nearest);
    f[17] = nearest_mine == StreetGraph::kUnreachable ? kFar : minutes10(nearest_mine);
    f[18] = busy_near;
    f[19] = aged;
    f[20] = whole[0];
    f[21] = whole[1];
    f[22] = whole[2];
  }
  for (const int32_t v : out.junction) local_[v] = -1;
}

}  // namespace fleetplay
