#pragma once
// A small mixed-integer linear program, solved with COIN-OR CBC (Debian's coinor-libcbc).
// The only file that includes CBC. CBC's solver driver keeps static state, so solves are
// serialised by a process-wide lock.
#include <vector>

namespace fleetplay {

class Milp {
 public:
  // Returns the column index.
  int add_column(double lower, double upper, double cost, bool integer);
  void add_row(const std::vector<int>& columns, const std::vector<double>& coefficients, double lower, double upper);
  int num_columns() const { return static_cast<int>(cost_.size()); }
  int num_rows() const { return static_cast<int>(row_lower_.size()); }

  struct Result {
    bool feasible = false;        // a solution was found
    bool optimal = false;         // proven optimal
    double objective = 0;         // of the best solution
    double bound = 0;             // best proven lower bound
    std::vector<double> values;   // column values of the best solution
  };
  Result minimize(double time_limit_s) const;

 private:
  std::vector<double> lower_, upper_, cost_;
  std::vector<char> integer_;
  std::vector<std::vector<std::pair<int, double>>> column_entries_;
  std::vector<double> row_lower_, row_upper_;
};

}  // namespace fleetplay
