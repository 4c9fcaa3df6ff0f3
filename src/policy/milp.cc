#include "policy/milp.h"

#include <coin/Cbc_C_Interface.h>
#include <coin/Clp_C_Interface.h>

#include <cmath>
#include <mutex>

namespace fleetplay {
namespace {
std::mutex& cbc_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

int Milp::add_column(double lower, double upper, double cost, bool integer) {
  lower_.push_back(lower);
  upper_.push_back(upper);
  cost_.push_back(cost);
  integer_.push_back(integer);
  column_entries_.emplace_back();
  return num_columns() - 1;
}

void Milp::add_row(const std::vector<int>& columns, const std::vector<double>& coefficients, double lower, double upper) {
  const int row = num_rows();
  for (size_t k = 0; k < columns.size(); ++k) column_entries_[columns[k]].emplace_back(row, coefficients[k]);
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
}

Milp::Result Milp::minimize(double time_limit_s) const {
  std::vector<int> start(1, 0), index;
  std::vector<double> value;
  for (const auto& col : column_entries_) {
    for (const auto& [row, coef] : col) {
      index.push_back(row);
      value.push_back(coef);
    }
    start.push_back(static_cast<int>(index.size()));
  }
  // The LP relaxation first (Clp): network-like programs (the oracle's) are mostly
  // integral already, which proves optimality without branch and bound.
  {
    Clp_Simplex* lp = Clp_newModel();
    Clp_setLogLevel(lp, 0);
    Clp_loadProblem(lp, num_columns(), num_rows(), start.data(), index.data(), value.data(), lower_.data(),
                    upper_.data(), cost_.data(), row_lower_.data(), row_upper_.data());
    Clp_setMaximumSeconds(lp, time_limit_s);
    Clp_initialSolve(lp);
    const bool solved = Clp_isProvenOptimal(lp);
    const double* x = solved ? Clp_getColSolution(lp) : nullptr;
    bool integral = solved;
    for (int c = 0; integral && c < num_columns(); ++c)
      if (integer_[c] && std::abs(x[c] - std::round(x[c])) > 1e-7) integral = false;
    if (integral) {
      Result r;
      r.feasible = r.optimal = true;
      r.objective = r.bound = Clp_objectiveValue(lp);
      r.values.assign(x, x + num_columns());
      for (int c = 0; c < num_columns(); ++c)
        if (integer_[c]) r.values[c] = std::round(r.values[c]);
      Clp_deleteModel(lp);
      return r;
    }
    Clp_deleteModel(lp);
  }
  std::lock_guard<std::mutex> lock(cbc_mutex());
  Cbc_Model* model = Cbc_newModel();
  Cbc_loadProblem(model, num_columns(), num_rows(), start.data(), index.data(), value.data(), lower_.data(),
                  upper_.data(), cost_.data(), row_lower_.data(), row_upper_.data());
  for (int c = 0; c < num_columns(); ++c)
    if (integer_[c]) Cbc_setInteger(model, c);
  Cbc_setObjSense(model, 1);
  Cbc_setLogLevel(model, 0);
  Cbc_setMaximumSeconds(model, time_limit_s);
  Cbc_solve(model);
  Result r;
  r.optimal = Cbc_isProvenOptimal(model);
  const double* sol = Cbc_getColSolution(model);
  r.feasible = sol != nullptr && !Cbc_isProvenInfeasible(model) && (r.optimal || Cbc_numberSavedSolutions(model) > 0 || Cbc_bestSolution(model));
  if (r.feasible) {
    r.values.assign(sol, sol + num_columns());
    r.objective = Cbc_getObjValue(model);
  }
  r.bound = r.optimal ? r.objective : Cbc_getBestPossibleObjValue(model);
  Cbc_deleteModel(model);
  return r;
}

}  // namespace fleetplay
