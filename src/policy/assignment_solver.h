#pragma once
// The optimal assignment of persons to distinct objects (persons <= objects, every person
// assigned) maximising the total integer benefit, by shortest augmenting paths (Jonker and
// Volgenant 1987; the rectangular form of Crouse 2016): persons enter one at a time, each
// along a Dijkstra search over reduced costs, so the work is at most persons^2 * objects
// whatever the benefits. Bertsekas' auction, which the instantaneous-assignment baseline
// used before, reaches an optimum too, but where persons value the same objects nearly
// alike (the lookahead's states: a dozen free taxis, a dozen requests, integer epochs) its
// bids raise prices by 1 at a time: 200-450 bids a call on the SF large cut
// (docs/notebook/2026-12-21-the-auctions-price-war.md).
//
// Among equally good assignments it keeps earlier persons' choices: a person takes the
// nearest (lowest-cost) free object, ties to the lower index, and a later person displaces
// an earlier one only along a strictly cheaper path.
#include <cstdint>
#include <vector>

namespace fleetplay {

class AssignmentSolver {
 public:
  // benefit[i * objects + j]; assignment[i] = object of person i. Returns the total benefit.
  int64_t solve(int persons, int objects, const int64_t* benefit, int32_t* assignment);
  // The same minimising cost[i * objects + j] (travel times, no copy into benefits): the
  // assignment solve() gives for benefit = -cost. Returns the total cost.
  int64_t solve_costs(int persons, int objects, const int32_t* cost, int32_t* assignment);

 private:
  // The checks and the total (of the matrix's own entries) around solve_min.
  template <typename T, bool negate>
  int64_t solve_checked(int persons, int objects, const T* m, int32_t* assignment);
  template <typename T, bool negate>
  void solve_min(int persons, int objects, const T* m, int32_t* assignment);

  std::vector<int64_t> u_, v_, shortest_;
  std::vector<int32_t> row_of_col_, path_, unassigned_, rows_seen_, cols_seen_;
  std::vector<uint8_t> scanned_;
};

}  // namespace fleetplay
