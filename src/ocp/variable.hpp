#pragma once
// One component of the per-grid-point variable vector
//   z = [ states x (n_x) | controls u (n_u) | algebraic v (n_v) | parameters p (n_p) ]
// (algebraic: implicit derivatives ζ, multipliers λ, velocity corrections γ: variables with no
// dynamics of their own; parameters: time-invariant values, a body mass or the final time, held
// equal at every grid point by the transcription's continuity rows p_k = p_{k−1}, so that every
// grid point's functions see them and the KKT matrix stays banded). Bounds apply at every grid
// point; `initial` and `final` replace them at the first and last mesh point when set (theory
// guide: y_0 ∈ [y_0L, y_0U], y_n ∈ [y_fL, y_fU], same for controls).
#include <limits>
#include <optional>
#include <string>

namespace musco {

enum class VariableKind { State = 0, Control = 1, Algebraic = 2, Parameter = 3 };
constexpr int kNumVariableKinds = 4;
const char* toString(VariableKind kind);

struct Bounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  static Bounds fixed(double value) { return {value, value}; }
  static Bounds free() { return {}; }
};

struct VariableInfo {
  std::string name;
  Bounds bounds;
  std::optional<Bounds> initial;  // at mesh point 0 instead of `bounds`
  std::optional<Bounds> final;    // at mesh point n instead of `bounds`
  double guess = 0.0;             // constant initial guess over the grid
  /// Exists at Hermite–Simpson interval midpoints only (the velocity correction γ̄): fixed at 0
  /// at mesh points (and everywhere in a trapezoidal transcription).
  bool midpointOnly = false;
};

}  // namespace musco
