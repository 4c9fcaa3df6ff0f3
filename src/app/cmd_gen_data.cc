// `fleetplay gen-data`: random states labelled by one-agent-at-a-time rollout, the training
// data of the GNN (Fig. 2), or with --visit the states a policy meets in its own episodes
// (DAgger: run/visited_state.h). --labeller online-play labels with online play over a trained
// network instead (approximate policy iteration: the next network imitates rollout over the
// last). Appends to the file, so an interrupted run resumes where it stopped; state i depends
// only on (seed, i), so the file is the same whatever the number of jobs and however often
// the run was interrupted.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "app/commands.h"
#include "app/job_farm.h"
#include "app/registries.h"
#include "learn/gnn_policy.h"
#include "learn/training_data.h"
#include "policy/core_policies.h"
#include "policy/rollout.h"
#include "run/run_episode.h"
#include "scenario/scenario.h"
#include "run/visited_state.h"
#include "util/input_error.h"
#include "util/interrupt.h"
#include "util/output_dir.h"
#include "util/thread_pool.h"
#include "util/progress.h"

namespace fleetplay {
namespace {

struct GenDataOptions {
  ScenarioOptions scenario;
  std::string demand = "medium", out, world = "model";
  std::string visit;  // empty: random states
  std::string labeller = "rollout";  // or online-play
  int64_t states = 1000;
  int jobs = 0;
  bool progress = false;
};

// Labelled state i: the same for any number of jobs, threads or ranks (its own seeds).
// With a visitor, the state it meets (visited_state); else a random one. The record's base
// controls (the later agents' in the features) are greedy's whatever the labeller rolls out
// over: the GNN policy's features show the later agents greedy's controls.
LabelledState label_state(int64_t i, uint64_t seed, const Scenario& scenario, const DemandModel& demand,
                          RolloutPolicy& rollout, BasePolicy& greedy, Policy* visitor, Controls& chosen) {
  LabelledState s;
  s.index = i;
  Rng state_rng(mix_seed(seed, static_cast<uint64_t>(i), 0x7374617465ull));  // "state"
  Rng policy_rng(mix_seed(seed, static_cast<uint64_t>(i), 0x6c6162656cull));  // "label"
  s.state = visitor ? visited_state(scenario, demand, *visitor, state_rng)
                    : random_training_state(*scenario.graph, demand, scenario.taxis, scenario.horizon, state_rng);
  rollout.decide(s.state, policy_rng, chosen);
  s.base.resize(chosen.size());
  greedy.controls(s.state, s.base.data());
  s.chosen = chosen;
  return s;
}

// Names what made the labels and, with a visitor, the states (resuming must use the same).
std::string labeller_text(const RolloutPolicy& labeller, const std::string& name, const PolicyParams& p,
                          const std::string& model_dir, const std::string& visit) {
  const RolloutOptions& r = labeller.options();
  std::string text;
  if (model_dir.empty()) {
    text = name + " samples=" + std::to_string(r.samples) + " lookahead=" + std::to_string(r.lookahead) +
           " base=" + r.base + " futures=" + (r.futures == Futures::kStochastic ? "stochastic" : "certainty-equivalent");
  } else {
    // The networks by their bytes, not their folder: a file resumes from a copied or moved
    // model, and not from one retrained in place (its labels would mix two labellers).
    text = name + " samples=" + std::to_string(r.samples) + " lookahead=" + std::to_string(labeller.lookahead_steps()) +
           " model=" + shared_gnn_model(model_dir)->info.weights_hash + " terminal=" + terminal_cost_name(r.terminal) +
           " stops=" + (r.stops == Stops::kAny ? "any" : "base");
  }
  // Named only when it gates (SUMO's epochs), so files of the plain argmin resume.
  if (r.deviate_z > 0) {
    char gate[48];
    std::snprintf(gate, sizeof gate, " deviate_z=%g", r.deviate_z);
    text += gate;
  }
  if (r.boardings == Boardings::kBase) text += " boardings=base";  // named only when set, as the gate
  if (r.gnn_steps >= 0) text += " gnn_steps=" + std::to_string(r.gnn_steps);  // named only when set, as the gate
  if (!visit.empty()) {
    text += " states=visited-by-" + visit;
    if (p.has(visit + ".model")) text += " model=" + p.text(visit + ".model");
  }
  return text;
}

// Rank 0 of mpirun: hands out blocks of states from `have` on, writes the blocks in order
// as they become contiguous (each flushed whole, as the threads' writer does).
int gen_data_on_ranks(JobFarm& farm, const GenDataOptions& o, int64_t have, int64_t per_job,
                      const std::function<std::string(long)>& work, std::ofstream& out) {
  std::vector<long> todo;
  for (int64_t first = have; first < o.states; first += per_job) todo.push_back(static_cast<long>(first));
  Progress progress("gen-data", static_cast<int>(todo.size()), o.progress || Progress::stderr_is_terminal());
  std::map<int64_t, std::string> waiting;
  int64_t written = have;
  const auto start = std::chrono::steady_clock::now();
  farm.run(todo, work, [&](long first, const std::string& records) {
    waiting.emplace(first, records);
    for (auto it = waiting.find(written); it != waiting.end(); it = waiting.find(written)) {
      out << it->second;
      out.flush();
      if (!out) throw InputError(o.out, 0, std::string("cannot write the training data: ") + std::strerror(errno));
      written = std::min<int64_t>(written + per_job, o.states);
      waiting.erase(it);
      progress.tick();
    }
  });
  progress.finish();
  if (interrupted()) {
    std::fprintf(stderr, "fleetplay: interrupted: %s holds %lld of %lld states; the same command resumes it\n",
                 o.out.c_str(), static_cast<long long>(written), static_cast<long long>(o.states));
    return interrupted_exit_code();
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %lld states in %.1f s, %.1f states/s, %d ranks -> %s\n", static_cast<long long>(o.states - have), secs,
              (o.states - have) / std::max(secs, 1e-9), farm.ranks(), o.out.c_str());
  return 0;
}

int gen_data(const GenDataOptions& o) {
  handle_interrupts();
  fleetplay_policies().check({o.labeller});
  const ScenarioConfig config = o.scenario.load_for(o.world);
  Scenario scenario = build_scenario(config);
  const DemandModel& demand = scenario.demand(o.demand);
  // One thread per labelling job; the rollout's defaults filled in (the labeller's text names them).
  PolicyEnv env = policy_env(scenario, *scenario.model, demand, 1);
  const PolicyRegistry& registry = fleetplay_policies();
  env.params = registry.with_defaults(o.labeller, env.params);
  auto declares = [&](const std::string& key) {
    for (const PolicyParamInfo& k : registry.find(o.labeller)->params)
      if (k.key == key) return true;
    return false;
  };
  // The paper's features show the later agents greedy's controls, so its networks train only on
  // labels of rollout over greedy (or over a trained network); the city family learns from any
  // expert (rollout-ce over auction-cover on large maps). The header names the base; `train`
  // checks it.
  std::string model_dir;
  if (declares("model")) {
    model_dir = resolve_gnn_model_dir(env.params.text(o.labeller + ".model"), *scenario.graph, scenario.taxis, demand.name);
    env.params.set(o.labeller + ".model", model_dir);
  }
  const std::unique_ptr<Policy> labeller = registry.make(o.labeller, env);  // a model of another map fails here
  const auto* rollout = dynamic_cast<const RolloutPolicy*>(labeller.get());
  if (!rollout)
    throw InputError("--labeller " + o.labeller + ": a labeller is a rollout-type policy" +
                     (declares("switching") ? " over a fixed network (" + o.labeller + ".switching=off)" : std::string()));
  const TrainingDataHeader header = training_data_header(*scenario.graph, scenario.taxis, demand, scenario.horizon,
                                                         labeller_text(*rollout, o.labeller, env.params, model_dir, o.visit),
                                                         config.seed);
  // Greedy's controls for the records' base (label_state), one per labelling job.
  auto make_greedy = [&] { return std::make_unique<BasePolicy>(registry.make("greedy", env), "greedy"); };
  // The visitor of --visit, one per labelling job (policies are not shared between threads).
  auto make_visitor = [&]() -> std::unique_ptr<Policy> {
    if (o.visit.empty()) return nullptr;
    return registry.make(o.visit, policy_env(scenario, *scenario.model, demand, 1));
  };
  if (!o.visit.empty()) make_visitor();  // an unknown policy or a model of another map fails here, once

  // Under mpirun: the ranks label blocks of states; rank 0 owns the file and writes them in
  // order. A rank labels one state at a time with one thread (the ranks are the jobs).
  JobFarm* farm = job_farm();
  if (farm && o.jobs > 0)
    throw InputError("--jobs under mpirun: each rank labels with one thread and the ranks are the jobs (mpirun -np N); drop --jobs");
  constexpr int64_t kStatesPerJob = 16;  // a message per 16 states: their labelling dwarfs it
  std::unique_ptr<Policy> farm_policy, farm_visitor;
  std::unique_ptr<BasePolicy> farm_greedy;
  auto farm_work = [&](long first) {
    if (!farm_policy) farm_policy = registry.make(o.labeller, env), farm_visitor = make_visitor(), farm_greedy = make_greedy();
    Controls chosen;
    std::string records;
    for (int64_t i = first; i < std::min<int64_t>(first + kStatesPerJob, o.states); ++i)
      records += format_record(label_state(i, config.seed, scenario, demand, *dynamic_cast<RolloutPolicy*>(farm_policy.get()),
                                           *farm_greedy, farm_visitor.get(), chosen));
    return records;
  };
  if (farm && farm->rank() != 0) {
    farm->run({}, farm_work, {});
    return 0;
  }

  int64_t have = 0;
  // A regular file with data resumes; anything else (a fresh path, a device) gets a header.
  if (std::filesystem::is_regular_file(o.out) && std::filesystem::file_size(o.out) > 0) {
    const TrainingData existing = read_training_data(o.out);
    check_training_header(existing.header, header, o.out, true);
    for (size_t i = 0; i < existing.states.size(); ++i)
      if (existing.states[i].index != static_cast<int64_t>(i))
        throw InputError(o.out + ": record " + std::to_string(i + 1) + " has index " +
                         std::to_string(existing.states[i].index) + ", expected " + std::to_string(i));
    have = static_cast<int64_t>(existing.states.size());
    if (existing.valid_bytes < static_cast<int64_t>(std::filesystem::file_size(o.out))) {
      std::fprintf(stderr, "%s: dropping an unfinished last line (an interrupted write)\n", o.out.c_str());
      std::filesystem::resize_file(o.out, static_cast<uintmax_t>(existing.valid_bytes));
    }
  } else {
    if (std::filesystem::path(o.out).has_parent_path()) create_output_dir(std::filesystem::path(o.out).parent_path().string());
    std::ofstream first(o.out);
    first << format_header(header);
    first.flush();
    if (!first) throw InputError(o.out, 0, std::string("cannot write the training data: ") + std::strerror(errno));
  }
  std::printf("gen-data: %s, %d taxis, demand %s (%.1f requests/h), labeller %s, seed %llu\n", header.map_name.c_str(),
              scenario.taxis, demand.name.c_str(), demand.requests_per_hour(), header.labeller.c_str(),
              static_cast<unsigned long long>(config.seed));
  if (have >= o.states) {
    std::printf("%s already holds %lld states (asked for %lld): nothing to do\n", o.out.c_str(),
                static_cast<long long>(have), static_cast<long long>(o.states));
    return 0;
  }
  if (have > 0) std::printf("resuming at state %lld of %lld\n", static_cast<long long>(have), static_cast<long long>(o.states));
  std::ofstream out(o.out, std::ios::app | std::ios::binary);
  if (!out) throw InputError(o.out + ": cannot append");
  if (farm) return gen_data_on_ranks(*farm, o, have, kStatesPerJob, farm_work, out);

  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  Progress progress("gen-data", static_cast<int>(o.states - have), o.progress || Progress::stderr_is_terminal());
  std::atomic<int64_t> next{have};
  std::mutex mutex;
  std::condition_variable ready;
  std::map<int64_t, std::string> done;
  std::string failure;
  int64_t labels = 0, pickups = 0, moves = 0;
  int labelling = jobs;  // workers still labelling
  bool write_failed = false;
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    try {
      const std::unique_ptr<Policy> policy = registry.make(o.labeller, env);
      auto* rollout = dynamic_cast<RolloutPolicy*>(policy.get());
      const std::unique_ptr<Policy> visitor = make_visitor();
      const std::unique_ptr<BasePolicy> greedy = make_greedy();
      Controls chosen;
      for (int64_t i; !interrupted() && (i = next.fetch_add(1)) < o.states;) {
        const LabelledState s = label_state(i, config.seed, scenario, demand, *rollout, *greedy, visitor.get(), chosen);
        int64_t l = 0, p = 0, mv = 0;
        for (int a = 0; a < scenario.taxis; ++a)
          if (s.state.agents[a].available()) {
            ++l;
            p += chosen[a].type == ControlType::kPickup;
            mv += chosen[a].type == ControlType::kMove;
            // The networks' heads score boardings and moves; a dispatch is neither.
            if (chosen[a].type == ControlType::kDispatch)
              throw InputError("gen-data: the labeller dispatches taxis to requests elsewhere (dispatch = "
                               "committed); label with a base that moves them (dispatch = moves)");
          }
        std::lock_guard<std::mutex> lock(mutex);
        done.emplace(i, format_record(s));
        labels += l, pickups += p, moves += mv;
        ready.notify_one();
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (failure.empty()) failure = e.what();
      next = o.states;
    }
    std::lock_guard<std::mutex> lock(mutex);
    --labelling;
    ready.notify_one();
  };
  // Worker 0 writes the records in index order as soon as they are contiguous, each flushed
  // whole; the others label.
  int64_t written = have;
  auto writer = [&] {
    {
      std::unique_lock<std::mutex> lock(mutex);
      while (written < o.states && failure.empty() && (labelling > 0 || done.count(written))) {
        ready.wait(lock, [&] { return !failure.empty() || done.count(written) || labelling == 0; });
        while (done.count(written)) {
          out << done[written];
          done.erase(written++);
          out.flush();
          if (!out) {
            failure = std::string("cannot write the training data: ") + std::strerror(errno);
            write_failed = true;
            next = o.states;
            return;
          }
          progress.tick();
        }
      }
    }
  };
  ThreadPool(jobs + 1).run_on_all([&](int w) { w == 0 ? writer() : worker(); });
  progress.finish();
  if (write_failed) throw InputError(o.out, 0, failure);
  if (!failure.empty()) throw std::runtime_error("labelling failed: " + failure);
  if (interrupted()) {
    std::fprintf(stderr, "fleetplay: interrupted: %s holds %lld of %lld states; the same command resumes it\n",
                 o.out.c_str(), static_cast<long long>(written), static_cast<long long>(o.states));
    return interrupted_exit_code();
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %lld states (%lld free-taxi labels: %lld board, %lld move, %lld stay) in %.1f s, %.1f states/s, %d jobs -> %s\n",
              static_cast<long long>(o.states - have), static_cast<long long>(labels), static_cast<long long>(pickups),
              static_cast<long long>(moves), static_cast<long long>(labels - pickups - moves), secs,
              (o.states - have) / std::max(secs, 1e-9), jobs, o.out.c_str());
  return 0;
}

}  // namespace

Command add_gen_data_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "gen-data",
      "Label random states with one-agent-at-a-time rollout: training data for the GNN (resumable, appends to --out)");
  auto o = std::make_shared<GenDataOptions>();
  o->scenario.add_to(*cmd);
  cmd->add_option("--demand", o->demand, "demand level the states and the rollout's futures are drawn from (default medium)");
  cmd->add_option("--states", o->states, "total states the file should hold (default 1000)")->check(CLI::Range(1, 100000000));
  cmd->add_option("--out", o->out, "data file; appended to and resumed when it exists")->required();
  add_world_option(*cmd, o->world, "whose planning model the states are of (default: model)");
  cmd->add_option("--visit", o->visit,
                  "label the states POLICY meets in its own model-world episodes (at a decision epoch uniform in "
                  "[0, horizon); --horizon sets how long they run) instead of random states: DAgger, e.g. --visit gnn "
                  "--param gnn.model=DIR to teach a network the states it gets itself into");
  cmd->add_option("--labeller", o->labeller,
                  "what labels the states: rollout (over greedy, the paper's) or online-play (rollout over a trained "
                  "network, --param online-play.model=DIR: approximate policy iteration, the next network imitating it)")
      ->check([](const std::string& name) {
        return fleetplay_policies().find(name) ? std::string() : "unknown policy '" + name + "'";
      });
  cmd->add_option("--jobs", o->jobs, "labelling threads (default: every core)")->check(CLI::Range(1, 256));
  cmd->add_flag("--progress", o->progress, "progress line even when stderr is not a terminal");
  cmd->footer("The labels' rollout is set like any policy: --param rollout.samples=N, rollout.lookahead=T (or "
              "online-play.samples=N, ... with --labeller online-play).");
  return [o] { return gen_data(*o); };
}

}  // namespace fleetplay
