// Algorithm sections of a model (MLS 11.1) as equations, for the passes after the flat model.
//
// A section is one vector equation for the variables it assigns (MLS 11.1.2): its statements
// become the body of a generated function M$algorithm<n> whose inputs are what the body reads from
// the model (variables, time, der(), pre(), relations: so that relations keep their events) and
// whose outputs are the elements of the assigned variables, and the section becomes
// (a, b) = M$algorithm<n>(...). The functions have scalars only, so a for-statement whose iterator
// subscripts an array is unrolled (its range a literal, as flatten evaluates parameter ranges).
// flatten/FunctionOutputs then splits the function per output, so matching, BLT, index reduction
// (through derivatives generated from the body) and code generation treat it like any function.
// An assigned variable the body may read before assigning it, or may leave unassigned, starts
// from its start value, a discrete one from pre(v) (MLS 11.1.2): an extra input.
//
// A when-statement (MLS 11.2.7) becomes a when-equation whose branch k is
// (a, b) = M$algorithm<n>$when<j>$branch<k>(...), every branch computing all the variables the
// statement assigns, each starting from pre(v), so an unassigned one keeps its value. Statements
// outside when-statements stay one function. A read of a variable that a later part of the
// section assigns becomes the value the section starts it from, which is what it reads there.
// A top-level assert() that reads nothing the section assigns becomes an assertion of the model,
// a top-level terminate() of a when-branch an equation of its when-equation. What does not fit
// these forms stays in FlatModel::algorithms with the reason, for dae/Lower to report (U001).
#pragma once

#include "flat/FlatModel.h"

namespace vmt::flatten {

void algorithmsAsEquations(flat::FlatModel& model);

}  // namespace vmt::flatten
