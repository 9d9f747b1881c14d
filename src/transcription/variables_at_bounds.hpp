#pragma once
// Which variables an iterate holds at one of their bounds, grouped like the constraint groups
// (one group per variable and bound side), for the message of a failed solve: a muscle whose
// excitation sits at 1 over 0.6–0.8 s is why its coordinate's moment cannot be matched.
//   variable j at grid k is at its upper bound when  u_kj − x_kj ≤ ε (u_kj − l_kj)
//   (ε · max(1, |u_kj|) when the other bound is infinite), and likewise at its lower bound;
//   fixed variables (l = u) and infinite bounds are never reported.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "transcription/transcription.hpp"

namespace musco {

struct VariableAtBound {
  std::string what;       ///< "control 'soleus_r'": the variable's kind and name
  bool upper = false;     ///< at its upper bound (else its lower)
  double bound = 0;       ///< the bound's value (at the first grid point of the group)
  int points = 0;         ///< grid points where it sits there
  int gridPoints = 0;     ///< grid points of the variable
  double t0 = 0, t1 = 0;  ///< time span of those points
};

/// Groups of variables at a bound at x, most grid points first (then upper before lower and by
/// name), at most `maxGroups`; `relativeTolerance` is ε above.
std::vector<VariableAtBound> findVariablesAtBounds(const Transcription& transcription,
                                                   const Eigen::VectorXd& x,
                                                   double relativeTolerance, int maxGroups);

}  // namespace musco
