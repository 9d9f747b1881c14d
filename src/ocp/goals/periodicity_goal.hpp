#pragma once
// Periodicity and symmetry of chosen variables (Moco's MocoPeriodicityGoal with its
// MocoPeriodicityGoalPair: an initial variable, a final variable, and `negate`): for each pair
// i of columns (a_i, b_i) of the point variables z and sign s_i = −1 (negate) or +1,
//   r_i(z_0, z_N) = z_N[b_i] − s_i z_0[a_i]           (m rows; units of the variables)
// i.e. x_f − x_0 = 0 for a = b, x_f + x_0 = 0 negated, and for symmetric gaits the left
// variable's final value against the right one's initial value (a ≠ b). As an endpoint
// constraint r = 0 (Moco's default mode); as a cost Σ_i w r_i² (ocp/squared_residual.hpp).
// Inputs [z_0 | z_N] (2 n_z); r is affine: ∂r_i/∂z_N[b_i] = 1, ∂r_i/∂z_0[a_i] = −s_i, no
// Hessian (ocp/linear_function.hpp).
#include <memory>
#include <string>
#include <vector>

#include "ocp/linear_function.hpp"

namespace musco {

struct PeriodicityPair {
  int initial = 0;  ///< a: column of z whose initial value is compared
  int final = 0;    ///< b: column of z whose final value is compared
  bool negate = false;
};

/// Throws musco::Error when a column lies outside [0, numPointVariables) or no pair is given.
std::shared_ptr<LinearFunction> makePeriodicityResidual(std::string name, int numPointVariables,
                                                        const std::vector<PeriodicityPair>& pairs);

}  // namespace musco
