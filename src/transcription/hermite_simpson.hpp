#pragma once
// Hermite–Simpson transcription, separated form (theory guide, "Hermite–Simpson
// transcription"): n intervals, grid points at mesh points and interval midpoints (P = 2,
// 2n + 1 in all); states, controls and algebraic variables all live at every grid point.
// Local points of interval i: p = 0 (mesh i−1), p = 1 (midpoint, bar), p = 2 (mesh i).
//   hermite_i(η, F) = ½ (η_{i−1} + η_i) + h/8 (F(η_{i−1}) − F(η_i))
//   simpson_i(F)    = h/6 (F(η_{i−1}) + 4 F(η̄_i) + F(η_i))
//   Hermite defect, every state j:  x̄_{j,i} − hermite_i(x_j, f_j) = 0
//     stencil a = (−½, 1, −½),  b = (−h/8, 0, h/8)
//     with a MidpointCorrection c (kinematic constraints): x̄_{j,i} − hermite_i − c_j(z̄_i) = 0
//   Simpson defect, every state j:  x_{j,i} − x_{j,i−1} − simpson_i(f_j) = 0
//     stencil a = (−1, 0, 1),   b = (−h/6, −4h/6, −h/6)
//   optional (TranscriptionOptions::interpolateMidpointControls), every control j:
//     x̄_{j,i} − (x_{j,i−1} + x_{j,i})/2 = 0      a = (−½, 1, −½)
//   parameters, every parameter j:  p̄_{j,i} − p_{j,i−1} = 0  a = (−1, 1, 0)
//                                    p_{j,i} − p̄_{j,i} = 0    a = (0, −1, 1)
//   integral cost: Σ_i simpson_i(L)     quadrature q = (h/6, 4h/6, h/6)
//   path constraints at mesh points i = 0..n (the guide's g and f_im rows); at midpoints too
//   only for PathConstraint::atMidpoints (the guide's implicit multibody residual at ī).
// Midpoint controls and algebraic variables are otherwise free (no interpolation).
#include "transcription/transcription.hpp"

namespace musco {

class HermiteSimpson : public Transcription {
 public:
  /// `problem` must outlive the transcription; options.scheme is ignored.
  HermiteSimpson(const OcpProblem& problem, const TranscriptionOptions& options);
  /// `parameters`: add the parameter continuity rows (problems with parameters).
  static SchemeDefinition definition(double h, bool interpolateMidpointControls,
                                     bool parameters = false);
};

}  // namespace musco
