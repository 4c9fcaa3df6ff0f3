#pragma once
// The DP state of Sec. II-C: x_k = (nu_k, tau_k, r_k), agent locations, remaining trip
// times and the outstanding (not yet picked up) requests; and the per-agent controls.
#include <cstdint>
#include <vector>

namespace fleetplay {

struct Request {
  int32_t id = -1;       // unique within an episode, increasing with arrival
  int32_t pickup = -1;   // node rho_r
  int32_t dropoff = -1;  // node delta_r
  int32_t arrival = 0;   // epoch k_r in which it entered the system
};

struct Agent {
  int32_t node = 0;      // nu: the intersection it is at, or arrives at when transit > 0
  int32_t transit = 0;   // epochs left on the current edge before reaching `node`
  int32_t tau = 0;       // epochs left of the passenger trip; 0 = no passenger
  int32_t dropoff = -1;  // the passenger's dropoff node while tau > 0
  // The street it came to `node` by (-1: unknown, every turn open). With a turn-aware graph
  // (world sumo) it decides which neighbours SUMO lets it drive to next without a detour;
  // without turns nothing reads it, and the planning step sets it on moves only.
  int32_t street = -1;

  // The paper's "available": no passenger and standing at an intersection.
  bool available() const { return tau == 0 && transit == 0; }
};

struct State {
  int32_t time = 0;  // k, counted from 0
  std::vector<Agent> agents;
  std::vector<Request> outstanding;  // in arrival order
  int32_t next_request_id = 0;
};

// kDispatch sends a free taxi to a request waiting elsewhere, committed: it drives there by
// the shortest way, boards it and takes it to its dropoff, busy all along (SUMO drives it on
// one route of its own: `auction.commit`). Not one of the paper's controls: its policies
// move a taxi one junction a decision and may send it elsewhere at the next.
enum class ControlType : uint8_t { kStay, kMove, kPickup, kDispatch };

// One agent's control. Ignored (the agent follows its trip or edge) unless the agent is
// available.
struct Control {
  ControlType type = ControlType::kStay;
  // kMove: the neighbouring node; kPickup: the request id, or -1 for the oldest request
  // waiting at the agent's node; kDispatch: the request id.
  int32_t target = -1;

  static Control stay() { return {ControlType::kStay, -1}; }
  static Control move(int32_t node) { return {ControlType::kMove, node}; }
  static Control pickup(int32_t request_id = -1) { return {ControlType::kPickup, request_id}; }
  static Control dispatch(int32_t request_id) { return {ControlType::kDispatch, request_id}; }
  bool operator==(const Control& o) const { return type == o.type && target == o.target; }
  bool operator!=(const Control& o) const { return !(*this == o); }
};

using Controls = std::vector<Control>;

}  // namespace fleetplay
