// SUMO's own taxi dispatchers as policies: the policy names the algorithm, the SUMO world
// runs it, and fleetplay only injects the requests.
#include <stdexcept>

#include "run/sumo_world.h"

namespace fleetplay {
namespace {

class SumoDispatcher : public Policy {
 public:
  explicit SumoDispatcher(std::string algorithm) : algorithm_(std::move(algorithm)) {}
  std::string delegated_dispatcher() const override { return algorithm_; }
  void decide(const State&, Rng&, Controls&) override {
    throw std::logic_error("sumo:" + algorithm_ + " dispatches inside SUMO; nothing asks it to decide");
  }

 private:
  std::string algorithm_;
};

}  // namespace

void register_sumo_dispatchers(PolicyRegistry& registry) {
  const std::pair<const char*, const char*> algorithms[] = {
      {"greedyClosest", "SUMO's dispatcher: the reservation with the shortest travel time to pickup first"},
      {"greedy", "SUMO's dispatcher: reservations in order, each to the closest free taxi"},
      {"greedyShared", "SUMO's greedy dispatcher with ride sharing"},
      {"routeExtension", "SUMO's dispatcher extending taxi routes with reservations on the way"}};
  for (const auto& [name, summary] : algorithms) {
    const std::string algorithm = name;
    registry.add({"sumo:" + algorithm, summary, {}, false, "sumo"},
                 [algorithm](const PolicyEnv&) { return std::make_unique<SumoDispatcher>(algorithm); });
  }
}

}  // namespace fleetplay
