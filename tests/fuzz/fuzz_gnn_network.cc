// A network file (pickup.net / move.net): text header, then float32 weights. What it
// returns must run: one forward pass on the 3 x 3 grid when the network is for 9 nodes.
#include <sstream>

#include "fuzz_support.h"
#include "learn/gnn_network.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fleetplay;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const GnnNetwork net = GnnNetwork::read(in, "fuzz.net");
    const GnnArchitecture& a = net.architecture();
    if (a.nodes != 9) return 0;
    static const GcnAdjacency adjacency = gcn_adjacency(fuzz::grid3());
    std::vector<float> node(static_cast<size_t>(a.nodes) * a.node_channels, 1.0f), global(a.global, 1.0f), out(a.outputs);
    GnnNetwork::Workspace ws;
    net.forward(adjacency, node.data(), global.data(), 1, out.data(), ws);
  } catch (const InputError&) {
  }
  return 0;
}
