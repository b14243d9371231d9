// Derivatives of function bodies: index reduction and the analytic Jacobian differentiate through
// calls of user functions; a function without a derivative annotation (MLS 12.7.1) gets one
// generated from its algorithm, by forward-mode differentiation statement by statement:
//   1. every Real input, output and protected variable v gets a companion der_v (inputs of the
//      derivative function after the original inputs, as MLS 12.7.1 orders them);
//   2. an assignment v := e of a Real v becomes der_v := d(e); v := e (derivative first: e may
//      read the old v), where d(e) is the time derivative of e from the symbolic core, with
//      der_x for each Real x and 0 for Integer and Boolean variables (piecewise constant);
//      bindings of protected variables likewise;
//   3. if, for and while keep their conditions and ranges, with their bodies differentiated;
//      return and break stay;
//   4. the derivative function f$der returns der_y and is itself differentiated (f$der$der, ...)
//      up to kDepth times, enough for position functions in index-3 mechanics and their Jacobian.
// Functions that cannot be differentiated (external ones, arrays, several outputs, calls of
// functions without derivatives, ranges depending on Real variables) keep none, and say why.
#pragma once

#include "flat/FlatModel.h"

namespace vmt::differentiate {

constexpr int kDepth = 3;

// Appends the derivative functions to model.functions and sets `derivative` of the functions
// they differentiate; sets `noDerivative` (the reason) of the others.
void addFunctionDerivatives(flat::FlatModel& model);

}  // namespace vmt::differentiate
