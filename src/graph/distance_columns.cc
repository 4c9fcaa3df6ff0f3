#include "graph/distance_columns.h"

#include <algorithm>

#include "graph/street_graph.h"

namespace fleetplay {

void DistanceColumns::start(int stride) {
  stride_ = stride;
  used_ = 0;
  table_.resize(static_cast<size_t>(g_->num_nodes()) * stride_);
  column_of_.assign(g_->num_nodes(), -1);
  distances_id_ = g_->distances_id();
}

int32_t DistanceColumns::fill(int32_t target) {
  const int32_t c = used_++;
  const int n = g_->num_nodes();
  for (int v = 0; v < n; ++v) table_[static_cast<size_t>(v) * stride_ + c] = g_->distance(v, target);
  column_of_[target] = c;
  return c;
}

bool DistanceColumns::columns(const int32_t* targets, int k, int32_t* slots) {
  if (k > kMaxColumns) return false;
  // At least k columns (a call may name k different targets), 32 at first: a few cache
  // lines a row.
  if (distances_id_ != g_->distances_id() || stride_ < k) start(std::max({32, stride_, k}));
  for (int i = 0; i < k; ++i) {
    int32_t c = column_of_[targets[i]];
    if (c < 0) {
      if (used_ == stride_) {
        // Full: twice as wide up to kMaxColumns, else empty; this call's targets again
        // (they fit: stride_ >= k).
        start(std::min(kMaxColumns, 2 * stride_));
        i = -1;
        continue;
      }
      c = fill(targets[i]);
    }
    slots[i] = c;
  }
  return true;
}

}  // namespace fleetplay
