#pragma once
// The goals that integrate weighted squares of chosen point variables, all SumOfSquares
// integrands (ocp/sum_of_squares.hpp: L = Σ_j w_j z_{c_j}², ∂L/∂z_{c_j} = 2 w_j z_{c_j},
// ∂²L/∂z_{c_j}² = 2 w_j), named by what they square:
//   sum of squared states (Moco's MocoSumSquaredStateGoal)   J = ∫ Σ_j w_j x_j² dt
//   implicit-derivative regularisation                       J = ∫ Σ_j υ_j² dt
//     (Moco's minimize_implicit_multibody_accelerations: the implicit mode's accelerations υ)
//   multiplier penalty                                       J = ∫ Σ_k λ_k² dt
//     (theory guide: w_λ Σ_i simpson_i(‖λ‖²), Moco's minimize_lagrange_multipliers)
// The goal's weight (w_λ, the regularisation's weight) is the cost term's (OcpProblem::addCost).
#include <memory>
#include <string>
#include <vector>

#include "ocp/sum_of_squares.hpp"

namespace musco {

/// `columns` and `weights` (one each): the states' columns in z and w_j.
std::shared_ptr<SumOfSquares> makeSumSquaredStatesGoal(std::string name, int numPointVariables,
                                                       const std::vector<int>& columns,
                                                       const std::vector<double>& weights);
/// `columns`: the υ (implicit accelerations) or λ (multipliers) columns, each weighted 1.
std::shared_ptr<SumOfSquares> makeSquaredVariablesRegularization(std::string name,
                                                                 int numPointVariables,
                                                                 const std::vector<int>& columns);

}  // namespace musco
