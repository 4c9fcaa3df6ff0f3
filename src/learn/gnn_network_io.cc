// The network file: a text header (the architecture) and the weights as little-endian float32.
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>

#include "learn/gnn_network.h"
#include "util/input_error.h"

namespace fleetplay {

void GnnNetwork::write(std::ostream& out) const {
  out << "fleetplay-gnn-network 1\n";
  out << "nodes " << arch_.nodes << " node_channels " << arch_.node_channels << " global " << arch_.global
      << " outputs " << arch_.outputs << "\n";
  out << "gcn";
  for (int w : arch_.gcn_widths) out << " " << w;
  out << "\nmlp";
  for (int w : arch_.mlp_widths) out << " " << w;
  out << "\nfloats " << parameter_count() << "\n";
  for (const auto* layers : {&gcn_, &mlp_})
    for (const DenseLayer& l : *layers) {
      out.write(reinterpret_cast<const char*>(l.weight.data()), static_cast<std::streamsize>(sizeof(float) * l.weight.size()));
      out.write(reinterpret_cast<const char*>(l.bias.data()), static_cast<std::streamsize>(sizeof(float) * l.bias.size()));
    }
}

namespace {
std::vector<int> read_widths(const std::string& line, const std::string& key, const std::string& where) {
  std::istringstream s(line);
  std::string k;
  s >> k;
  if (k != key) throw InputError(where + ": expected a '" + key + "' line, found '" + line + "'");
  std::vector<int> widths;
  int w;
  while (s >> w) widths.push_back(w);
  return widths;
}
}  // namespace

GnnNetwork GnnNetwork::read(std::istream& in, const std::string& where) {
  static_assert(sizeof(float) == 4, "float32 weights");
  std::string line;
  std::getline(in, line);
  if (line != "fleetplay-gnn-network 1")
    throw InputError(where + ": not a fleetplay GNN network file (version 1), first line '" + line + "'");
  GnnArchitecture arch;
  std::getline(in, line);
  {
    std::istringstream s(line);
    std::string k1, k2, k3, k4;
    if (!(s >> k1 >> arch.nodes >> k2 >> arch.node_channels >> k3 >> arch.global >> k4 >> arch.outputs) ||
        k1 != "nodes" || k2 != "node_channels" || k3 != "global" || k4 != "outputs")
      throw InputError(where + ": line 2: expected 'nodes N node_channels C global G outputs O', found '" + line + "'");
  }
  std::getline(in, line);
  arch.gcn_widths = read_widths(line, "gcn", where + ": line 3");
  std::getline(in, line);
  arch.mlp_widths = read_widths(line, "mlp", where + ": line 4");
  // A file that cannot hold the weights its header asks for is refused before they are
  // allocated (the header could ask for hundreds of MB).
  const std::streampos here = in.tellg();
  if (here >= 0 && in.seekg(0, std::ios::end)) {
    const std::streamoff left = in.tellg() - here;
    in.seekg(here);
    int64_t widths = 0;
    for (int w : arch.gcn_widths) widths += std::max(w, 0);
    for (int w : arch.mlp_widths) widths += std::max(w, 0);
    // Each layer has at least width weights and width biases: a lower bound, in 64 bits.
    if (left < static_cast<std::streamoff>(8 * widths)) throw InputError(where + ": the file is too short for its architecture");
  }
  in.clear();
  GnnNetwork net;
  try {
    net = GnnNetwork(arch);
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what());
  }
  std::getline(in, line);
  if (line != "floats " + std::to_string(net.parameter_count()))
    throw InputError(where + ": line 5: expected 'floats " + std::to_string(net.parameter_count()) +
                     "' for this architecture, found '" + line + "'");
  for (auto* layers : {&net.gcn_, &net.mlp_})
    for (DenseLayer& l : *layers) {
      in.read(reinterpret_cast<char*>(l.weight.data()), static_cast<std::streamsize>(sizeof(float) * l.weight.size()));
      in.read(reinterpret_cast<char*>(l.bias.data()), static_cast<std::streamsize>(sizeof(float) * l.bias.size()));
    }
  if (!in) throw InputError(where + ": the file ends before its " + std::to_string(net.parameter_count()) + " weights");
  for (const auto* layers : {&net.gcn_, &net.mlp_})
    for (const DenseLayer& l : *layers)
      for (const auto* v : {&l.weight, &l.bias})
        for (float f : *v)
          if (!std::isfinite(f)) throw InputError(where + ": a weight is not a finite number");
  net.prepare();
  return net;
}

}  // namespace fleetplay
