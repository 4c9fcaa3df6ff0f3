#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <thread>

#include "app/commands.h"
#include "policy/registry.h"
#include "run/episode.h"
#include "run/evaluation.h"
#include "run/results_writer.h"
#include "util/input_error.h"

namespace fleetplay {

Command add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run one episode of a scenario and print its summary");
  auto opts = std::make_shared<ScenarioOptions>();
  auto policy = std::make_shared<std::string>();
  auto demand = std::make_shared<std::string>();
  auto world = std::make_shared<std::string>("model");
  auto out = std::make_shared<std::string>();
  opts->add_to(*cmd);
  cmd->add_option("--policy", *policy, "dispatch policy (default: the scenario's run.policy)");
  cmd->add_option("--demand", *demand, "demand level (default: medium if the scenario has it, else its first)");
  cmd->add_option("--world", *world, "world that moves the taxis: model (the paper's DP)")
      ->check(CLI::IsMember({"model"}));
  cmd->add_option("--out", *out, "folder for results.csv (one row)");
  return [=] {
    ScenarioConfig config = opts->load();
    const std::string policy_name = policy->empty() ? config.policy : *policy;
    check_policy_names({policy_name});
    const Scenario scenario = build_scenario(config);
    std::string level = *demand;
    if (level.empty()) {
      const auto names = scenario.demand_names();
      level = std::find(names.begin(), names.end(), "medium") != names.end() ? "medium" : names.front();
    }
    const DemandModel& d = scenario.demand(level);
    const uint64_t seed = episode_seed(config.seed, 0);
    const EpisodeResult r = run_model_episode(scenario, d, policy_name, seed,
                                              std::max(1u, std::thread::hardware_concurrency()));
    const ResultRow row = make_row(scenario.name, *world, level, policy_name, 0, seed, r);
    std::printf("scenario   %s (%d nodes, %d edges), world %s\n", scenario.name.c_str(),
                scenario.graph->num_nodes(), scenario.graph->num_edges(), world->c_str());
    std::printf("fleet      %d taxis, horizon %d epochs of %.0f s\n", scenario.taxis, scenario.horizon, scenario.epoch_s);
    std::printf("demand     %s: %.1f requests/hour expected\n", level.c_str(), d.requests_per_hour());
    std::printf("policy     %s, seed %llu\n", policy_name.c_str(), static_cast<unsigned long long>(seed));
    std::printf("requests   %d, served %d (%.0f%%)\n", r.requests, r.served,
                r.requests ? 100.0 * r.served / r.requests : 100.0);
    std::printf("wait       total %.1f min, mean %.2f min, p90 %.2f min per request\n", row.total_wait_min,
                row.mean_wait_min, row.p90_wait_min);
    std::printf("decisions  %.3f ms mean, %.3f ms max\n", r.decision_ms_mean, r.decision_ms_max);
    if (!out->empty()) {
      std::filesystem::create_directories(*out);
      write_results_csv(*out + "/results.csv", {row});
      std::printf("wrote      %s/results.csv\n", out->c_str());
    }
    return 0;
  };
}

}  // namespace fleetplay
