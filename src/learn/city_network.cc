#include "learn/city_network.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Core>

#include "util/input_error.h"

namespace fleetplay {
namespace {

DenseLayer dense(int in, int out, bool bias) {
  DenseLayer l;
  l.in = in;
  l.out = out;
  l.weight.assign(static_cast<size_t>(in) * out, 0.0f);
  if (bias) l.bias.assign(out, 0.0f);
  return l;
}

}  // namespace

std::string CityArchitecture::describe() const {
  return "city: " + std::to_string(channels) + " features, " + std::to_string(layers) + " layers of " +
         std::to_string(hidden) + ", heads " + std::to_string(head) + " (ego network " + std::to_string(hops()) + " hops)";
}

CityNetwork::CityNetwork(const CityArchitecture& a) : arch_(a) {
  if (a.channels < 1 || a.hidden < 1 || a.layers < 0 || a.head < 1 || a.candidate_channels < 0)
    throw std::invalid_argument("city network: empty layer");
  layers_.push_back(dense(a.channels, a.hidden, true));
  for (int k = 0; k < a.layers; ++k) {
    layers_.push_back(dense(a.hidden, a.hidden, true));
    layers_.push_back(dense(a.hidden, a.hidden, false));
  }
  layers_.push_back(dense(a.move_input(), a.head, true));
  layers_.push_back(dense(a.head, 1, true));
  layers_.push_back(dense(a.pickup_input(), a.head, true));
  layers_.push_back(dense(a.head, 1, true));
}

int64_t CityNetwork::parameter_count() const {
  int64_t n = 0;
  for (const DenseLayer& l : layers_) n += static_cast<int64_t>(l.weight.size() + l.bias.size());
  return n;
}

namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMap = Eigen::Map<const Matrix>;
using Map = Eigen::Map<Matrix>;
using RowVec = Eigen::Matrix<float, 1, Eigen::Dynamic>;

ConstMap weights(const DenseLayer& l) { return ConstMap(l.weight.data(), l.out, l.in); }
Eigen::Map<const RowVec> bias(const DenseLayer& l) { return Eigen::Map<const RowVec>(l.bias.data(), l.out); }

}  // namespace

float CityNetwork::forward(const CityInput& in, bool pickup, std::vector<float>& scores, Workspace& ws) const {
  const int H = arch_.hidden, C = arch_.channels, L = arch_.layers, cc = arch_.candidate_channels;
  if (static_cast<int>(in.level_end.size()) < L + 2)
    throw std::invalid_argument("city network: the ego network is " + std::to_string(in.level_end.size() - 1) +
                                " hops deep, the network needs " + std::to_string(L + 1));
  // Layer k reads the junctions within L + 1 - k hops (k = 0: the encoder): a prefix of rows.
  const int encoded = in.level_end[L + 1];
  ws.h.resize(static_cast<size_t>(encoded) * H);
  ws.next.resize(ws.h.size());
  ws.agg.resize(ws.h.size());
  const ConstMap x(in.x.data(), encoded, C);
  Map h(ws.h.data(), encoded, H);
  h.noalias() = x * weights(encoder()).transpose();
  h = (h.rowwise() + bias(encoder())).cwiseMax(0.0f);
  for (int k = 0; k < L; ++k) {
    const int rows = in.level_end[L - k];
    Map agg(ws.agg.data(), rows, H), next(ws.next.data(), rows, H);
    for (int v = 0; v < rows; ++v) {
      agg.row(v).setZero();
      for (int e = in.nb_offset[v]; e < in.nb_offset[v + 1]; ++e) agg.row(v) += h.row(in.nb[e]);
      const int deg = in.nb_offset[v + 1] - in.nb_offset[v];
      if (deg > 0) agg.row(v) /= static_cast<float>(deg);
    }
    next.noalias() = h.topRows(rows) * weights(self(k)).transpose();
    next.noalias() += agg * weights(neighbours(k)).transpose();
    h.topRows(rows) += (next.rowwise() + bias(self(k))).cwiseMax(0.0f);
  }
  // The move head over every candidate at once: [h_c, h_s, x_c - x_s, candidate features].
  const int K = in.candidates(), Z = arch_.move_input();
  ws.z.resize(static_cast<size_t>(std::max(K, 1)) * std::max(Z, arch_.pickup_input()));
  ws.y.resize(static_cast<size_t>(std::max(K, 1)) * arch_.head);
  Map z(ws.z.data(), K, Z);
  for (int c = 0; c < K; ++c) {
    const int v = in.candidate[c];
    z.row(c).segment(0, H) = h.row(v);
    z.row(c).segment(H, H) = h.row(0);
    z.row(c).segment(2 * H, C) = x.row(v) - x.row(0);
    for (int i = 0; i < cc; ++i) z(c, 2 * H + C + i) = in.candidate_x[static_cast<size_t>(c) * cc + i];
  }
  Map y(ws.y.data(), K, arch_.head);
  y.noalias() = z * weights(head(0)).transpose();
  y = (y.rowwise() + bias(head(0))).cwiseMax(0.0f);
  scores.resize(K);
  Eigen::Map<Eigen::VectorXf>(scores.data(), K).noalias() = y * Eigen::Map<const Eigen::VectorXf>(head(1).weight.data(), arch_.head);
  for (float& s : scores) s += head(1).bias[0];
  if (!pickup) return 0.0f;
  Map zp(ws.z.data(), 1, arch_.pickup_input());
  zp.row(0).segment(0, H) = h.row(0);
  zp.row(0).segment(H, C) = x.row(0);
  Map yp(ws.y.data(), 1, arch_.head);
  yp.noalias() = zp * weights(head(2)).transpose();
  yp = (yp.rowwise() + bias(head(2))).cwiseMax(0.0f);
  return yp.row(0).dot(Eigen::Map<const RowVec>(head(3).weight.data(), arch_.head)) + head(3).bias[0];
}

void CityNetwork::write(std::ostream& out) const {
  out << "fleetplay-city-network 1\n";
  out << "channels " << arch_.channels << " candidate_channels " << arch_.candidate_channels << " hidden " << arch_.hidden
      << " layers " << arch_.layers << " head " << arch_.head << "\n";
  out << "floats " << parameter_count() << "\n";
  for (const DenseLayer& l : layers_) {
    out.write(reinterpret_cast<const char*>(l.weight.data()), static_cast<std::streamsize>(sizeof(float) * l.weight.size()));
    out.write(reinterpret_cast<const char*>(l.bias.data()), static_cast<std::streamsize>(sizeof(float) * l.bias.size()));
  }
}

CityNetwork CityNetwork::read(std::istream& in, const std::string& where) {
  std::string line;
  if (!std::getline(in, line) || line != "fleetplay-city-network 1")
    throw InputError(where + ": not a fleetplay city network file (expected 'fleetplay-city-network 1', found '" + line + "')");
  CityArchitecture a;
  std::getline(in, line);
  {
    std::istringstream s(line);
    std::string k1, k2, k3, k4, k5;
    if (!(s >> k1 >> a.channels >> k2 >> a.candidate_channels >> k3 >> a.hidden >> k4 >> a.layers >> k5 >> a.head) ||
        k1 != "channels" || k2 != "candidate_channels" || k3 != "hidden" || k4 != "layers" || k5 != "head")
      throw InputError(where + ": damaged architecture line '" + line + "'");
  }
  if (a.channels != kCityChannels || a.candidate_channels != kCityCandidateChannels)
    throw InputError(where + ": the network reads " + std::to_string(a.channels) + " features and " +
                     std::to_string(a.candidate_channels) + " candidate features, this fleetplay computes " +
                     std::to_string(kCityChannels) + " and " + std::to_string(kCityCandidateChannels) + ": retrain it");
  if (a.hidden < 1 || a.hidden > 4096 || a.layers < 0 || a.layers > 64 || a.head < 1 || a.head > 4096)
    throw InputError(where + ": implausible architecture '" + line + "'");
  CityNetwork net(a);
  std::getline(in, line);
  if (line != "floats " + std::to_string(net.parameter_count()))
    throw InputError(where + ": expected 'floats " + std::to_string(net.parameter_count()) + "', found '" + line + "'");
  for (DenseLayer& l : net.layers_)
    for (std::vector<float>* v : {&l.weight, &l.bias}) {
      in.read(reinterpret_cast<char*>(v->data()), static_cast<std::streamsize>(sizeof(float) * v->size()));
      if (!in) throw InputError(where + ": the weights end early (damaged file)");
      for (float f : *v)
        if (!std::isfinite(f)) throw InputError(where + ": a weight is not finite (damaged file)");
    }
  if (in.peek() != std::char_traits<char>::eof()) throw InputError(where + ": bytes after the weights (damaged file)");
  return net;
}

}  // namespace fleetplay
