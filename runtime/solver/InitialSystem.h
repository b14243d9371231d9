// The initialization system of a model whose initial conditions are more than start values of
// its states (Model::initialConditionCount() > 0): initial equations such as der(x) = 0, fixed
// start values of algebraic variables or derivatives.
//
// Unknowns: every y_i and y'_i of the differential entries; equations: the residual F(t0, y, y')
// and the initial conditions C(t0, y, y'), as many as there are states, so the system is square.
// It is solved by KINSOL (SUNDIALS): Newton's method with a line search, the dense Jacobian by
// KINSOL's difference quotients, from the start values as the first guess. The result is
// consistent, so IDA starts from it without IDACalcIC.
#pragma once

#include "solver/Model.h"

#include <sundials/sundials_context.h>

#include <string>
#include <vector>

namespace vmt::runtime {

class InitialSystem {
 public:
  InitialSystem(const Model& model, const double* p, double t0, SUNContext context);

  // y, yp: the start values in, consistent values out (y' of algebraic entries untouched).
  // Returns an empty string on success, else the failure report naming the largest residuals.
  std::string solve(double* y, double* yp, long* residualEvaluations);

  // Unknowns of the system (y and the states' y').
  std::size_t size() const { return model_.size() + states_.size(); }

  // For KINSOL's callback: g = [F; C] at the unknowns z.
  int evaluate(const double* z, double* g);

 private:
  void unpack(const double* z);
  std::string report(const std::string& error);

  const Model& model_;
  const double* p_;
  double t0_;
  SUNContext context_;
  std::vector<std::size_t> states_;  // indices of the differential entries
  std::vector<double> y_, yp_;        // the point being evaluated
  long evaluations_ = 0;
};

}  // namespace vmt::runtime
