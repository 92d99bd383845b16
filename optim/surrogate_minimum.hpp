#pragma once
// The minimiser of an RBF surrogate over the unit cube: the "pure exploitation" step of surrogate methods,
// f*_n = min s_n(y) in Gutmann's cycle of target values (Gutmann 2001, J. Global Optim. 19: 201–227, §4:
// the cycle ends with the local step that proposes the minimiser of the interpolant) and the local
// surrogate minimisation of Regis & Shoemaker 2005 (CORS-RBF, J. Global Optim. 31: 153–171, the step with
// distance threshold β = 0 in its cycle). The model is cheap and smooth (cubic kernel, C²), so the search
// uses its analytic gradient (RbfInterpolant::gradient): NLopt's limited-memory BFGS with bound
// constraints (LD_LBFGS; Liu & Nocedal 1989), from each start point, keeping the lowest value found.
// Deterministic (no random choice); cost per start O(iterations · n d).

#include <vector>

#include "optim/rbf_interpolant.hpp"
#include "optim/types.hpp"

namespace tmdopt::optim {

struct SurrogateMinimum {
  Point u;             ///< the best local minimiser found, in [0, 1]^d
  double value = 0.0;  ///< s(u)
};

/// Local minimisation of the fitted `model` over [0, 1]^d from every start (each inside the cube), at most
/// `max_model_evaluations` evaluations of s per start. Returns the lowest point found (a start itself when
/// no search improved on it). Throws InvalidInput when `starts` is empty.
SurrogateMinimum minimize_surrogate(const RbfInterpolant& model, const std::vector<Point>& starts,
                                    int max_model_evaluations = 500);

}  // namespace tmdopt::optim
