#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/commands.h"
#include "policy/registry.h"
#include "run/chart.h"
#include "run/evaluation.h"
#include "run/results_writer.h"
#include "util/input_error.h"
#include "util/progress.h"

namespace fleetplay {
namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate policies over demand levels and episodes; write results.csv and table.md");
  auto opts = std::make_shared<ScenarioOptions>();
  auto policies = std::make_shared<std::string>();
  auto demands = std::make_shared<std::string>();
  auto episodes = std::make_shared<int>(0);
  auto jobs = std::make_shared<int>(1);
  auto world = std::make_shared<std::string>("model");
  auto out = std::make_shared<std::string>();
  auto progress = std::make_shared<bool>(false);
  opts->add_to(*cmd);
  cmd->add_option("--policies", *policies, "comma-separated policies (default: the scenario's eval.policies)");
  cmd->add_option("--demands", *demands, "comma-separated demand levels (default: all of the scenario's)");
  cmd->add_option("--episodes", *episodes, "episodes per (demand, policy) (default: eval.episodes)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--jobs", *jobs, "episodes run at once (threads); results do not depend on it")->check(CLI::Range(1, 256));
  cmd->add_option("--world", *world, "world: model (the paper's DP)")->check(CLI::IsMember({"model"}));
  cmd->add_option("--out", *out, "output folder for results.csv and table.md")->required();
  cmd->add_flag("--progress", *progress, "report progress even when stderr is not a terminal");
  return [=] {
    ScenarioConfig config = opts->load();
    EvalSpec spec;
    spec.policies = policies->empty() ? config.eval_policies : split_list(*policies);
    check_policy_names(spec.policies);
    const Scenario scenario = build_scenario(config);
    spec.demands = demands->empty() ? (config.eval_demands.empty() ? scenario.demand_names() : config.eval_demands)
                                    : split_list(*demands);
    for (const auto& d : spec.demands) scenario.demand(d);
    spec.episodes = *episodes > 0 ? *episodes : config.eval_episodes;
    spec.jobs = *jobs;
    spec.seed = config.seed;
    spec.progress = *progress || Progress::stderr_is_terminal();
    std::filesystem::create_directories(*out);
    const std::vector<ResultRow> rows = run_evaluation(scenario, spec);
    write_results_csv(*out + "/results.csv", rows);
    const std::string title = scenario.name + " — " + std::to_string(scenario.taxis) + " taxis, " +
                              std::to_string(scenario.horizon) + " epochs of " +
                              std::to_string(static_cast<int>(scenario.epoch_s)) + " s, " +
                              std::to_string(spec.episodes) + " episodes, world " + *world + ", seed " +
                              std::to_string(spec.seed);
    const std::string table = format_table_md(rows, title);
    std::ofstream(*out + "/table.md") << table;
    std::string chart_message;
    const bool chart = write_chart(rows, *out, scenario.name + ": normalised total wait", &chart_message);
    std::printf("%s\nwrote %s/results.csv, %s/table.md%s\n", table.c_str(), out->c_str(), out->c_str(),
                chart ? (" and " + *out + "/chart.png").c_str() : "");
    if (!chart) std::fprintf(stderr, "fleetplay: %s\n", chart_message.c_str());
    return 0;
  };
}

}  // namespace fleetplay
