#pragma once
// One quintic Bézier segment and OpenSim's corner ("elbow") construction
// (../shared/docs/millard-curves.md §1–2; OpenSim 4.5.1 SegmentedQuinticBezierToolkit).
//
//   B(u; P) = Σ_{i=0}^{5} C(5,i) uⁱ (1−u)^{5−i} Pᵢ,  u ∈ [0, 1],  x(u) = B(u; X), y(u) = B(u; Y)
//   B′(u)  = 5  Σ_{i=0}^{4} C(4,i) uⁱ (1−u)^{4−i} (P_{i+1} − P_i)
//   B″(u)  = 20 Σ_{i=0}^{3} C(3,i) uⁱ (1−u)^{3−i} (P_{i+2} − 2P_{i+1} + P_i)
//
// Corner segment between (x₀, y₀, k₀) and (x₁, y₁, k₁) with scaled curviness c ∈ [0, 1]:
//   C = intersection of the two tangent lines (y_C taken on the second line; midpoint in x if
//   |k₀ − k₁| ≤ √ε), A = P₀ + c(C − P₀), B = P₁ + c(C − P₁),
//   X = (x₀, A_x, A_x, B_x, B_x, x₁),  Y = (y₀, A_y, A_y, B_y, B_y, y₁).
// The doubled interior points make d²y/dx² = 0 at both ends.
#include <array>

namespace musco {

using BezierPolygon = std::array<double, 6>;

struct QuinticBezierSegment {
  BezierPolygon x{};
  BezierPolygon y{};
};

/// B(u; p).
double calcBezierValue(double u, const BezierPolygon& p);
/// B′(u; p) (order 1) or B″(u; p) (order 2).
double calcBezierDerivativeU(double u, const BezierPolygon& p, int order);

/// OpenSim's scaling of a user curviness κ ∈ [0, 1]: c = 0.1 + 0.8 κ.
inline double scaleCurviness(double kappa) { return 0.1 + 0.8 * kappa; }

/// The corner segment above. Throws musco::Error naming `curveName` if c ∉ [0, 1] or the
/// points and slopes would give an S-shaped rather than a C-shaped segment.
QuinticBezierSegment calcCornerSegment(double x0, double y0, double k0, double x1, double y1,
                                       double k1, double c, const char* curveName);

}  // namespace musco
