// An evaluation keeps every finished episode: a failing episode is recorded with its seed
// and reason while the others go on, rows are on disk as episodes finish, and a resumed
// evaluation runs only what is missing, with the same rows as a fresh one.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "config/scenario_config.h"
#include "run/eval_store.h"
#include "run/evaluation.h"
#include "run/model_world.h"
#include "run/requests_writer.h"
#include "run/results_writer.h"
#include "policy/core_policies.h"
#include "test_support.h"
#include "util/input_error.h"

namespace fleetplay {
namespace {

Scenario default_scenario() {
  return build_scenario(testing::load_config(testing::source_dir() + "/configs/default.toml"));
}

EvalSpec small_spec() {
  EvalSpec spec;
  spec.policies = {"greedy", "auction"};
  spec.demands = {"low", "high"};
  spec.episodes = 3;
  spec.seed = 4;
  return spec;
}

EpisodeRunner model_runner(const Scenario& s) {
  static const WorldInfo model = model_world_info();
  static const ScenarioConfig config;
  return episode_runner(s, config, core_policies(), model, WorldSettings());
}

TEST(EvalFailures, OneFailingEpisodeIsRecordedAndTheRestGoOn) {
  const Scenario s = default_scenario();
  const EvalSpec spec = small_spec();
  const EpisodeRunner good = model_runner(s);
  const uint64_t bad_seed = episode_seed(spec.seed, 1);
  const EpisodeRunner flaky = [&](const std::string& d, const std::string& p, uint64_t seed, int threads) {
    if (p == "auction" && d == "high" && seed == bad_seed) throw std::runtime_error("SUMO went away");
    return good(d, p, seed, threads);
  };
  for (int threads : {1, 2}) {
    EvalExecution execution;
    execution.threads = threads;
    int streamed = 0;
    execution.on_row = [&](const ResultRow&, const EpisodeResult&) { ++streamed; };
    const EvalOutcome out = run_evaluation(s.name, "model", spec, flaky, execution);
    EXPECT_EQ(out.rows.size(), 11u);
    EXPECT_EQ(streamed, 11);
    ASSERT_EQ(out.failures.size(), 1u);
    EXPECT_EQ(out.failures[0].policy, "auction");
    EXPECT_EQ(out.failures[0].episode, 1);
    EXPECT_EQ(out.failures[0].seed, bad_seed);
    EXPECT_EQ(out.failures[0].reason, "SUMO went away");
  }
  // Bad input fails every episode alike: it stops the evaluation.
  const EpisodeRunner broken = [](const std::string&, const std::string&, uint64_t, int) -> EpisodeResult {
    throw InputError("city.net.xml: cannot open");
  };
  EXPECT_THROW(run_evaluation(s.name, "model", spec, broken, EvalExecution()), InputError);
}

TEST(EvalStore, RowsOnDiskAsTheyFinishAndResumeRunsOnlyTheRest) {
  const Scenario s = default_scenario();
  const EpisodeRunner runner = model_runner(s);
  const std::string fresh_dir = testing::temp_dir("eval_store_fresh"), dir = testing::temp_dir("eval_store_resumed");
  EvalSpec spec = small_spec();
  spec.episodes = 5;
  EvalStore fresh(fresh_dir, s.name, "model", spec, false, false, s.graph.get());
  EvalExecution all;
  all.on_row = [&](const ResultRow& r, const EpisodeResult& e) { fresh.add(r, &e); };
  run_evaluation(s.name, "model", spec, runner, all);
  const EvalOutcome expected = fresh.finish();
  ASSERT_EQ(expected.rows.size(), 20u);

  // Three episodes first (as if killed), their rows on disk at once.
  EvalSpec first = spec;
  first.episodes = 3;
  {
    EvalStore store(dir, s.name, "model", first, false, false, s.graph.get());
    EvalExecution e;
    e.on_row = [&](const ResultRow& r, const EpisodeResult& res) { store.add(r, &res); };
    run_evaluation(s.name, "model", first, runner, e);
    EXPECT_EQ(read_results_csv(dir + "/results.csv").size(), 12u);
  }
  // Resumed with five: only the missing eight run.
  EvalStore store(dir, s.name, "model", spec, true, false, s.graph.get());
  EXPECT_EQ(store.done().size(), 12u);
  EvalExecution rest;
  rest.skip = store.done();
  int ran = 0;
  rest.on_row = [&](const ResultRow& r, const EpisodeResult& res) {
    ++ran;
    store.add(r, &res);
  };
  run_evaluation(s.name, "model", spec, runner, rest);
  EXPECT_EQ(ran, 8);
  const EvalOutcome resumed = store.finish();
  ASSERT_EQ(resumed.rows.size(), expected.rows.size());
  for (size_t i = 0; i < resumed.rows.size(); ++i) {
    EXPECT_EQ(format_results_row(resumed.rows[i]).substr(0, 60), format_results_row(expected.rows[i]).substr(0, 60));
    EXPECT_EQ(resumed.rows[i].total_wait_min, expected.rows[i].total_wait_min);
  }
  // requests.csv too: in task order, the same as the fresh evaluation's.
  EXPECT_EQ(testing::read_file(dir + "/requests.csv"), testing::read_file(fresh_dir + "/requests.csv"));
  EXPECT_EQ(testing::read_file(dir + "/requests.csv").rfind(kRequestsHeader, 0), 0u);
  // Another seed cannot resume into the same folder.
  EvalSpec other = spec;
  other.seed = 5;
  EXPECT_THROW(EvalStore(dir, s.name, "model", other, true), InputError);
}

// A folder extended by a run of another policy (`eval --policies P --resume`) loses none of
// the earlier run's requests, and its table shows both runs' policies.
TEST(EvalStore, ExtendingAFolderWithAnotherPolicyKeepsTheEarlierRowsAndTabulatesBoth) {
  const Scenario s = default_scenario();
  const EpisodeRunner runner = model_runner(s);
  const std::string dir = testing::temp_dir("eval_store_extended");
  EvalSpec greedy = small_spec();
  greedy.policies = {"greedy"};
  EvalSpec auction = small_spec();
  auction.policies = {"auction"};
  auto run = [&](const EvalSpec& spec, bool resume) {
    EvalStore store(dir, s.name, "model", spec, resume, false, s.graph.get());
    EvalExecution e;
    e.skip = store.done();
    e.on_row = [&](const ResultRow& r, const EpisodeResult& res) { store.add(r, &res); };
    run_evaluation(s.name, "model", spec, runner, e);
    const EvalOutcome out = store.finish();
    EXPECT_EQ(out.rows.size(), 6u);
    return store.folder_rows();
  };
  run(greedy, false);
  const std::string greedy_requests = testing::read_file(dir + "/requests.csv");
  const size_t greedy_lines = std::count(greedy_requests.begin(), greedy_requests.end(), '\n');
  ASSERT_GT(greedy_lines, 1u);
  const std::vector<ResultRow> folder = run(auction, true);
  ASSERT_EQ(folder.size(), 12u);
  EXPECT_EQ(folder.front().policy, "auction");
  EXPECT_EQ(folder.back().policy, "greedy");
  const std::string both = testing::read_file(dir + "/requests.csv");
  EXPECT_NE(both.find(",greedy,"), std::string::npos);
  EXPECT_NE(both.find(",auction,"), std::string::npos);
  EXPECT_GT(static_cast<size_t>(std::count(both.begin(), both.end(), '\n')), greedy_lines);
  EXPECT_EQ(read_results_csv(dir + "/results.csv").size(), 12u);
  // Run again, nothing new: the same files (no row twice).
  run(auction, true);
  EXPECT_EQ(testing::read_file(dir + "/requests.csv"), both);
  // Another seed cannot extend it: greedy's rows there are of the first seed.
  EvalSpec other_seed = auction;
  other_seed.seed = 5;
  other_seed.policies = {"greedy"};
  EXPECT_THROW(run(other_seed, true), InputError);  // greedy's rows there have the other seed
}

TEST(EvalStore, FailuresAreWrittenAndRunAgainOnResume) {
  const std::string dir = testing::temp_dir("eval_store_failures");
  const EvalSpec spec = small_spec();
  {
    EvalStore store(dir, "s", "sumo", spec, false);
    store.add(EvalFailure{"s", "sumo", "high", "greedy", 2, episode_seed(spec.seed, 2), "killed, \"hard\"\nreally"});
    const EvalOutcome out = store.finish();
    ASSERT_EQ(out.failures.size(), 1u);
  }
  const auto back = read_failures_csv(dir + "/failures.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].reason, "killed, \"hard\" really");
  EXPECT_EQ(back[0].episode, 2);
  // A worker of this evaluation skips it; a resumed evaluation runs it again.
  EXPECT_EQ(EvalStore(dir, "s", "sumo", spec, true, true).settled().size(), 1u);
  EXPECT_EQ(EvalStore(dir, "s", "sumo", spec, true).settled().size(), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/failures.csv"));
}

}  // namespace
}  // namespace fleetplay
