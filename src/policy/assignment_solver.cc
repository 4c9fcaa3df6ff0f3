#include "policy/assignment_solver.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace fleetplay {

int64_t AssignmentSolver::solve(int persons, int objects, const int64_t* benefit, int32_t* assignment) {
  return solve_checked<int64_t, true>(persons, objects, benefit, assignment);
}

int64_t AssignmentSolver::solve_costs(int persons, int objects, const int32_t* cost, int32_t* assignment) {
  return solve_checked<int32_t, false>(persons, objects, cost, assignment);
}

template <typename T, bool negate>
int64_t AssignmentSolver::solve_checked(int persons, int objects, const T* m, int32_t* assignment) {
  if (persons > objects) throw std::invalid_argument("AssignmentSolver: more persons than objects");
  if (persons == 0) return 0;
  solve_min<T, negate>(persons, objects, m, assignment);
  int64_t total = 0;
  for (int i = 0; i < persons; ++i) total += m[static_cast<size_t>(i) * objects + assignment[i]];
  return total;
}

// Minimises the total of value(i, j) = (negate ? -1 : 1) * m[i * objects + j]. Any sign will
// do: each person's potential starts at its lowest value, so reduced costs start >= 0.
template <typename T, bool negate>
void AssignmentSolver::solve_min(int persons, int objects, const T* m, int32_t* assignment) {
  v_.assign(objects, 0);
  u_.resize(persons);
  row_of_col_.assign(objects, -1);
  path_.resize(objects);  // set by each search's first scan
  std::fill(assignment, assignment + persons, -1);
  // Row reduction: each person's potential its lowest cost (every reduced cost >= 0), and a
  // person whose cheapest object (the lowest index among equals) is still free takes it:
  // where persons want different objects, no search is needed.
  unassigned_.clear();
  auto value = [](T x) { return negate ? -static_cast<int64_t>(x) : static_cast<int64_t>(x); };
  for (int i = 0; i < persons; ++i) {
    const T* row = m + static_cast<size_t>(i) * objects;
    // The first of the lowest values: the lowest found by a loop without branches (which
    // the compiler vectorises; min_element's compare-and-branch mispredicts on rows like
    // these), then its first place.
    T lowest = row[0];  // of value(): the largest entry where negated
    for (int j = 1; j < objects; ++j) lowest = negate ? std::max(lowest, row[j]) : std::min(lowest, row[j]);
    int best = 0;
    while (row[best] != lowest) ++best;
    u_[i] = value(lowest);
    if (row_of_col_[best] < 0)
      row_of_col_[best] = i, assignment[i] = best;
    else
      unassigned_.push_back(i);
  }
  if (unassigned_.empty()) return;
  shortest_.resize(objects);
  scanned_.assign(objects, 0);  // and after each search back to 0 where it scanned
  for (int cur : unassigned_) {
    rows_seen_.clear();
    cols_seen_.clear();
    int64_t min_val = 0;
    int i = cur, sink = -1;
    while (sink < 0) {
      rows_seen_.push_back(i);
      const T* row = m + static_cast<size_t>(i) * objects;
      const int64_t base = min_val - u_[i];
      // The nearest column; among equals a free one (the path ends there), then the lower
      // index: the least key = 2 * distance + (taken). The first row's scan sets every
      // distance (they start infinite).
      int best = -1;
      int64_t best_key = std::numeric_limits<int64_t>::max();
      if (i == cur) {
        for (int j = 0; j < objects; ++j) {
          const int64_t d = shortest_[j] = base + value(row[j]) - v_[j];
          path_[j] = i;
          const int64_t key = 2 * d + (row_of_col_[j] >= 0);
          if (key < best_key) best_key = key, best = j;
        }
      } else {
        for (int j = 0; j < objects; ++j) {
          if (scanned_[j]) continue;
          const int64_t r = base + value(row[j]) - v_[j];
          int64_t d = shortest_[j];
          if (r < d) d = shortest_[j] = r, path_[j] = i;
          const int64_t key = 2 * d + (row_of_col_[j] >= 0);
          if (key < best_key) best_key = key, best = j;
        }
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
    for (int c : cols_seen_) v_[c] -= min_val - shortest_[c], scanned_[c] = 0;
    for (int j = sink;;) {  // flip the alternating path back to cur
      const int r = path_[j];
      row_of_col_[j] = r;
      std::swap(assignment[r], j);
      if (r == cur) break;
    }
  }
}

}  // namespace fleetplay
