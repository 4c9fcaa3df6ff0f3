#include "policy/assignment_solver.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace fleetplay {

int64_t AssignmentSolver::solve(int persons, int objects, const int64_t* benefit, int32_t* assignment) {
  if (persons > objects) throw std::invalid_argument("AssignmentSolver: more persons than objects");
  if (persons == 0) return 0;
  solve_dense(persons, objects, benefit, assignment);
  int64_t total = 0;
  for (int i = 0; i < persons; ++i) total += benefit[static_cast<size_t>(i) * objects + assignment[i]];
  return total;
}

void AssignmentSolver::solve_dense(int persons, int objects, const int64_t* benefit, int32_t* assignment) {
  // cost = top - benefit >= 0: the same optimum (every person is assigned once).
  const size_t cells = static_cast<size_t>(persons) * objects;
  const int64_t top = *std::max_element(benefit, benefit + cells);
  constexpr int64_t kInf = std::numeric_limits<int64_t>::max() / 4;
  v_.assign(objects, 0);
  u_.resize(persons);
  row_of_col_.assign(objects, -1);
  path_.assign(objects, -1);
  std::fill(assignment, assignment + persons, -1);
  // Row reduction: each person's potential its lowest cost (every reduced cost >= 0), and a
  // person whose cheapest object (the lowest index among equals) is still free takes it:
  // where persons want different objects, no search is needed.
  unassigned_.clear();
  for (int i = 0; i < persons; ++i) {
    const int64_t* b = benefit + static_cast<size_t>(i) * objects;
    const int best = static_cast<int>(std::max_element(b, b + objects) - b);  // the first of the highest
    u_[i] = top - b[best];
    if (row_of_col_[best] < 0)
      row_of_col_[best] = i, assignment[i] = best;
    else
      unassigned_.push_back(i);
  }
  for (int cur : unassigned_) {
    shortest_.assign(objects, kInf);
    scanned_.assign(objects, 0);
    rows_seen_.clear();
    cols_seen_.clear();
    int64_t min_val = 0;
    int i = cur, sink = -1;
    while (sink < 0) {
      rows_seen_.push_back(i);
      const int64_t* b = benefit + static_cast<size_t>(i) * objects;
      const int64_t base = min_val - u_[i] + top;
      // The nearest column; among equals a free one (the path ends there), then the lower
      // index: the least key = 2 * distance + (taken).
      int best = -1;
      int64_t best_key = std::numeric_limits<int64_t>::max();
      for (int j = 0; j < objects; ++j) {
        if (scanned_[j]) continue;
        const int64_t r = base - b[j] - v_[j];
        int64_t d = shortest_[j];
        if (r < d) d = shortest_[j] = r, path_[j] = i;
        const int64_t key = 2 * d + (row_of_col_[j] >= 0);
        if (key < best_key) best_key = key, best = j;
      }
      const int64_t lowest = shortest_[best];
      const bool best_free = row_of_col_[best] < 0;
      min_val = lowest;
      scanned_[best] = 1;
      cols_seen_.push_back(best);
      if (best_free)
        sink = best;
      else
        i = row_of_col_[best];
    }
    // Potentials keep every reduced cost non-negative and the assigned ones zero.
    u_[cur] += min_val;
    for (int r : rows_seen_)
      if (r != cur) u_[r] += min_val - shortest_[assignment[r]];
    for (int c : cols_seen_) v_[c] -= min_val - shortest_[c];
    for (int j = sink;;) {  // flip the alternating path back to cur
      const int r = path_[j];
      row_of_col_[j] = r;
      std::swap(assignment[r], j);
      if (r == cur) break;
    }
  }
}

}  // namespace fleetplay
