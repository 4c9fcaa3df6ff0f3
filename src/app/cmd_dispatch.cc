// `fleetplay dispatch`: the taxi dispatcher of a SUMO the user runs, over TraCI, as SUMO's
// external dispatchers do (tools/drt/drtOnline.py): SUMO started with
//   sumo -c X.sumocfg --device.taxi.dispatch-algorithm traci --remote-port P [--num-clients N]
// and fleetplay joining it; the same episode as `run --sumocfg X.sumocfg`.
#include "app/run_command.h"

namespace fleetplay {

Command add_dispatch_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "dispatch",
      "Dispatch the taxis of a running SUMO (sumo -c X.sumocfg --device.taxi.dispatch-algorithm traci --remote-port P) "
      "over TraCI until its scenario ends");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("--connect", o->connect, "host:port of the SUMO to dispatch (its --remote-port)")->required();
  cmd->add_option("--sumocfg", o->scenario.sumocfg, "the configuration that SUMO runs (its net and persons)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--order", o->order,
                  "this client's place when SUMO serves several (--num-clients): SUMO steps once every client has")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--tripinfo", o->tripinfo,
                  "where that SUMO writes its tripinfo (its --tripinfo-output), read for the waits when it ends; "
                  "without it the waits are as polled every epoch");
  cmd->add_option("--policy", o->policy, "dispatch policy (default: the embedded default's run.policy):" + policy_help());
  cmd->add_option("--demand", o->demand, "what the lookahead plans with: online (the default) or a demand file");
  cmd->add_option("--param", o->scenario.params, "policy parameter POLICY.KEY=VALUE (repeatable)");
  cmd->add_option("--config", o->scenario.config, "a scenario file for [sumo] settings and policy parameters");
  cmd->add_option("--out", o->out, "folder for results.csv and requests.csv");
  cmd->add_flag("--verbose", o->verbose, "log every control SUMO did not carry out");
  return [o] { return run_command(*o); };
}

}  // namespace fleetplay
