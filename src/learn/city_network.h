#pragma once
// The size-independent GNN ("city" family): shared weights over junctions, so one network
// runs on any street graph and any fleet size. Its input is city_features.h's ego network of
// the deciding agent.
//   h_0(v) = relu(E x_v + e)                                      every ego junction
//   h_k(v) = h_{k-1}(v) + relu(S_k h_{k-1}(v) + N_k mean_{u ~ v} h_{k-1}(u) + b_k)   k = 1..L
//   move score of candidate c (stay = the agent's node s):
//            M2 relu(M1 [h_L(c), h_L(s), x_c - x_s, candidate features] + m1) + m2
//   pickup logit: P2 relu(P1 [h_L(s), x_s] + p1) + p2
// (u ~ v: the streets of the ego network both ways.) A candidate's h_L depends on the
// junctions within L hops of it, so the ego network is L + 1 hops deep and the result is the
// one message passing over the whole graph would give (tested); each layer computes only the
// junctions the next one reads (a breadth-first prefix). Plain C++ here; city_training.cc
// builds the same in libtorch, and the two agree to 1e-5 (tested).
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "learn/city_features.h"
#include "learn/gnn_network.h"

namespace fleetplay {

struct CityArchitecture {
  int channels = kCityChannels, candidate_channels = kCityCandidateChannels;
  int hidden = 32, layers = 2, head = 64;
  int hops() const { return layers + 1; }
  int move_input() const { return 2 * hidden + channels + candidate_channels; }
  int pickup_input() const { return hidden + channels; }
  std::string describe() const;  // "city: 23 features, 2 layers of 32, heads 64"
};

class CityNetwork {
 public:
  struct Workspace {
    std::vector<float> h, next, agg, z, y;
  };

  CityNetwork() = default;
  explicit CityNetwork(const CityArchitecture& arch);  // zero weights

  const CityArchitecture& architecture() const { return arch_; }
  // In order: encoder, per layer (self, neighbours: no bias), move head 1, 2, pickup head 1, 2.
  std::vector<DenseLayer>& layers() { return layers_; }
  const std::vector<DenseLayer>& layers() const { return layers_; }
  int64_t parameter_count() const;

  // One input: move scores (one per candidate) into `scores`; the pickup logit returned when
  // `pickup` (else 0).
  float forward(const CityInput& in, bool pickup, std::vector<float>& scores, Workspace& ws) const;

  void write(std::ostream& out) const;
  static CityNetwork read(std::istream& in, const std::string& where);

 private:
  const DenseLayer& encoder() const { return layers_[0]; }
  const DenseLayer& self(int k) const { return layers_[1 + 2 * k]; }
  const DenseLayer& neighbours(int k) const { return layers_[2 + 2 * k]; }
  const DenseLayer& head(int i) const { return layers_[1 + 2 * arch_.layers + i]; }  // move 0, 1; pickup 2, 3

  CityArchitecture arch_;
  std::vector<DenseLayer> layers_;
};

}  // namespace fleetplay
