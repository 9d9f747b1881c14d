#pragma once
// Trapezoidal transcription (theory guide, "Trapezoidal transcription"): n + 1 mesh points,
// one grid point per interval (P = 1), h = (t_f − t_0)/n.
//   trap_i(F) = ½ h (F(η_{i−1}) + F(η_i))
//   defect, every state j, i = 1..n:   x_{j,i} − x_{j,i−1} − ½ h (f_j(z_{i−1}) + f_j(z_i)) = 0
//     stencil a = (−1, 1), b = (−h/2, −h/2)
//   parameters, every parameter j:     p_{j,i} − p_{j,i−1} = 0      a = (−1, 1)
//   integral cost:  Σ_i trap_i(L)      quadrature q = (h/2, h/2)
//   path constraints at i = 0..n.
// An implicit-derivative state (f_j = ζ_j) gets z_im,i = z_im,i−1 + trap_i(ζ) this way.
#include "transcription/transcription.hpp"

namespace musco {

class Trapezoidal : public Transcription {
 public:
  /// `problem` must outlive the transcription; options.scheme is ignored.
  Trapezoidal(const OcpProblem& problem, const TranscriptionOptions& options);
  /// `parameters`: add the parameter continuity rows (problems with parameters).
  static SchemeDefinition definition(double h, bool parameters = false);
};

}  // namespace musco
