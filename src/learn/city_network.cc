#include "learn/city_network.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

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

// y (+)= W x (+ b).
void affine(const DenseLayer& l, const float* x, float* y, bool accumulate) {
  for (int o = 0; o < l.out; ++o) {
    const float* w = l.weight.data() + static_cast<size_t>(o) * l.in;
    float sum = l.bias.empty() ? 0.0f : l.bias[o];
    for (int i = 0; i < l.in; ++i) sum += w[i] * x[i];
    y[o] = accumulate ? y[o] + sum : sum;
  }
}

void relu(float* v, int n) {
  for (int i = 0; i < n; ++i) v[i] = std::max(0.0f, v[i]);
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

float CityNetwork::forward(const CityInput& in, bool pickup, std::vector<float>& scores, Workspace& ws) const {
  const int H = arch_.hidden, C = arch_.channels, L = arch_.layers;
  if (static_cast<int>(in.level_end.size()) < L + 2)
    throw std::invalid_argument("city network: the ego network is " + std::to_string(in.level_end.size() - 1) +
                                " hops deep, the network needs " + std::to_string(L + 1));
  // Layer k reads the junctions within L + 1 - k hops (k = 0: the encoder).
  const int encoded = in.level_end[L + 1];
  ws.h.resize(static_cast<size_t>(encoded) * H);
  ws.next.resize(ws.h.size());
  ws.agg.resize(H);
  for (int v = 0; v < encoded; ++v) {
    affine(encoder(), in.x.data() + static_cast<size_t>(v) * C, ws.h.data() + static_cast<size_t>(v) * H, false);
    relu(ws.h.data() + static_cast<size_t>(v) * H, H);
  }
  for (int k = 0; k < L; ++k) {
    const int rows = in.level_end[L - k];
    for (int v = 0; v < rows; ++v) {
      std::fill(ws.agg.begin(), ws.agg.end(), 0.0f);
      const int deg = in.nb_offset[v + 1] - in.nb_offset[v];
      for (int e = in.nb_offset[v]; e < in.nb_offset[v + 1]; ++e) {
        const float* hu = ws.h.data() + static_cast<size_t>(in.nb[e]) * H;
        for (int i = 0; i < H; ++i) ws.agg[i] += hu[i];
      }
      if (deg > 0)
        for (int i = 0; i < H; ++i) ws.agg[i] /= static_cast<float>(deg);
      const float* hv = ws.h.data() + static_cast<size_t>(v) * H;
      float* out = ws.next.data() + static_cast<size_t>(v) * H;
      affine(self(k), hv, out, false);
      affine(neighbours(k), ws.agg.data(), out, true);
      for (int i = 0; i < H; ++i) out[i] = hv[i] + std::max(0.0f, out[i]);
    }
    std::copy(ws.next.begin(), ws.next.begin() + static_cast<ptrdiff_t>(rows) * H, ws.h.begin());
  }
  const float* hs = ws.h.data();
  const float* xs = in.x.data();
  const int cc = arch_.candidate_channels;
  ws.z.resize(std::max(arch_.move_input(), arch_.pickup_input()));
  ws.y.resize(arch_.head);
  scores.resize(in.candidates());
  for (int c = 0; c < in.candidates(); ++c) {
    const int v = in.candidate[c];
    const float* xv = in.x.data() + static_cast<size_t>(v) * C;
    std::copy(ws.h.data() + static_cast<size_t>(v) * H, ws.h.data() + static_cast<size_t>(v + 1) * H, ws.z.begin());
    std::copy(hs, hs + H, ws.z.begin() + H);
    for (int i = 0; i < C; ++i) ws.z[2 * H + i] = xv[i] - xs[i];
    std::copy(in.candidate_x.begin() + static_cast<ptrdiff_t>(c) * cc, in.candidate_x.begin() + static_cast<ptrdiff_t>(c + 1) * cc,
              ws.z.begin() + 2 * H + C);
    affine(head(0), ws.z.data(), ws.y.data(), false);
    relu(ws.y.data(), arch_.head);
    affine(head(1), ws.y.data(), &scores[c], false);
  }
  if (!pickup) return 0.0f;
  std::copy(hs, hs + H, ws.z.begin());
  std::copy(xs, xs + C, ws.z.begin() + H);
  affine(head(2), ws.z.data(), ws.y.data(), false);
  relu(ws.y.data(), arch_.head);
  float logit = 0;
  affine(head(3), ws.y.data(), &logit, false);
  return logit;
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
