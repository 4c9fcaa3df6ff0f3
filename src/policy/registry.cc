#include "policy/registry.h"

#include <functional>

#include "policy/auction.h"
#include "policy/greedy.h"
#include "policy/oracle.h"
#include "policy/rollout.h"
#include "policy/tss.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

// Rollout's parameters under `name` ("rollout" or "rollout-ce").
RolloutOptions rollout_options(const PolicyEnv& env, const std::string& name, int default_samples) {
  RolloutOptions o;
  o.samples = static_cast<int>(env.params.get(name + ".samples", default_samples));
  o.lookahead = static_cast<int>(env.params.get(name + ".lookahead", 10));
  const int threads = static_cast<int>(env.params.get(name + ".threads", 0));
  o.threads = threads > 0 ? threads : env.threads;
  return o;
}

struct Entry {
  PolicyInfo info;
  std::function<std::unique_ptr<Policy>(const PolicyEnv&)> make;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> list = {
      {{"greedy", "each free taxi heads for its nearest request, no coordination (the paper's base policy)", {}},
       [](const PolicyEnv& env) { return std::make_unique<GreedyPolicy>(*env.model); }},
      {{"rollout", "one-agent-at-a-time rollout over greedy, Monte-Carlo lookahead (Sec. III-A)",
        {{"samples", 5000, 1, 1e7, "Monte-Carlo trajectories per candidate control"},
         {"lookahead", 10, 0, 1000, "base-policy steps t before truncation"},
         {"threads", 0, 0, 256, "threads per decision (0 = the evaluation's share of the cores)"}}},
       [](const PolicyEnv& env) {
         return std::make_unique<RolloutPolicy>(env, rollout_options(env, "rollout", 5000),
                                                std::make_unique<GreedyHeuristic>(env.model->graph()));
       }},
      {{"rollout-ce", "one-agent-at-a-time rollout over auction with certainty-equivalent futures (Sec. IV-H)",
        {{"samples", 2000, 1, 1e7, "Monte-Carlo trajectories per candidate control"},
         {"lookahead", 10, 0, 1000, "base-policy steps t before truncation"},
         {"threads", 0, 0, 256, "threads per decision (0 = the evaluation's share of the cores)"}}},
       [](const PolicyEnv& env) {
         RolloutOptions o = rollout_options(env, "rollout-ce", 2000);
         o.certainty_equivalent = true;
         return std::make_unique<RolloutPolicy>(env, o, std::make_unique<AuctionHeuristic>(env.model->graph()));
       }},
      {{"auction", "instantaneous assignment of free taxis to requests by Bertsekas' auction (Sec. IV-F)", {}},
       [](const PolicyEnv& env) { return std::make_unique<AuctionPolicy>(*env.model); }},
      {{"tss", "two-step stochastic assignment over sampled next-epoch requests (Lowalekar et al. 2018)",
        {{"samples", 1000, 0, 1e6, "sampled next-epoch request sets"}}},
       [](const PolicyEnv& env) {
         return std::make_unique<TssPolicy>(env, static_cast<int>(env.params.get("tss.samples", 1000)));
       }},
      {{"oracle", "the minimum total wait knowing every future request (MILP, a lower bound)",
        {{"time_limit_s", 120, 0.1, 1e6, "CBC time limit per episode; past it the gap is reported"}}},
       [](const PolicyEnv& env) {
         return std::make_unique<OraclePolicy>(env, env.params.get("oracle.time_limit_s", 120));
       }},
  };
  return list;
}

}  // namespace

const std::vector<PolicyInfo>& registered_policies() {
  static const std::vector<PolicyInfo> infos = [] {
    std::vector<PolicyInfo> v;
    for (const auto& e : entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

bool is_registered_policy(const std::string& name) {
  for (const auto& e : entries())
    if (e.info.name == name) return true;
  return false;
}

void check_policy_names(const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (is_registered_policy(name)) continue;
    std::string known;
    for (const auto& e : entries()) known += (known.empty() ? "" : ", ") + e.info.name;
    throw InputError("unknown policy '" + name + "' (known: " + known + ")");
  }
}

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicyEnv& env) {
  check_policy_names({name});
  for (const auto& e : entries())
    if (e.info.name == name) return e.make(env);
  return nullptr;
}

}  // namespace fleetplay
