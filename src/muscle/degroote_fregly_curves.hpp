#pragma once
// The DeGrooteFregly2016 muscle curves (De Groote, Kinney, Rao & Fregly 2016, "Evaluation of
// direct collocation optimal control problem formulations for solving the muscle redundancy
// problem", Ann Biomed Eng 44:2922–2936, Supplementary Material; constants as in OpenSim's
// DeGrooteFregly2016Muscle). Specification: ../shared/docs/muscle-model.md §Curves.
// All arguments and results are dimensionless (normalized by lopt, vmax·lopt, lTs, Fmax).
//
// Active force–length, width scale w ≥ 1, x = (l̃M − 1)/w + 1:
//   f_L(l̃M) = Σ_{j=1..3} b1j·exp(−½ (x − b2j)² / (b3j + b4j·x)²)
// Passive force–length, kPE = 4, l̃min = 0.2, e0 = strain at one normalized force:
//   f_PE(l̃M) = [exp(kPE(l̃M − 1)/e0) − exp(kPE(l̃min − 1)/e0)] / [exp(kPE) − exp(kPE(l̃min − 1)/e0)]
// Force–velocity and inverse:
//   f_V(ṽ) = d1·ln(d2ṽ + d3 + √((d2ṽ + d3)² + 1)) + d4 = d1·asinh(d2ṽ + d3) + d4
//   ṽ(f_V) = (sinh((f_V − d4)/d1) − d3)/d2
// Tendon force–length and inverse, c1 = 0.2, c2 = 1, c3 = 0.2:
//   kT = ln((1 + c3)/c1)/(1 + εT0 − c2),  f_T(l̃T) = c1·exp(kT(l̃T − c2)) − c3,
//   l̃T(F̃T) = ln((F̃T + c3)/c1)/kT + c2;   df_T/dl̃T = kT·(f_T + c3).
//
// Every curve is a template on the scalar T (double, or Dual2<N> from dual.hpp for exact first
// and second derivatives); `calcCurveDerivatives` evaluates any of them with value, first and
// second derivative at a point.
#include <cmath>

#include "muscle/dual.hpp"

namespace musco {
namespace dgf {

// Active force–length Gaussians (b1j, b2j, b3j, b4j), j = 1..3.
constexpr double kActiveB[3][4] = {
    {0.8150671134243542, 1.055033428970575, 0.162384573599574, 0.063303448465465},
    {0.433004984392647, 0.716775413397760, -0.029947116970696, 0.200356847296188},
    {0.1, 1.0, 0.353553390593274, 0.0}};
constexpr double kPassiveStiffness = 4.0;    // kPE
constexpr double kMinNormFiberLength = 0.2;  // l̃min (f_PE = 0 there)
constexpr double kMaxNormFiberLength = 1.8;  // nominal upper bound on l̃M
constexpr double kForceVelocityD1 = -0.3211346127989808;
constexpr double kForceVelocityD2 = -8.149;
constexpr double kForceVelocityD3 = -0.374;
constexpr double kForceVelocityD4 = 0.8825327733249912;
constexpr double kTendonC1 = 0.2, kTendonC2 = 1.0, kTendonC3 = 0.2;
constexpr double kMinNormTendonForce = 0.0, kMaxNormTendonForce = 5.0;

/// f_L with width scale w (OpenSim's active_force_width_scale, ≥ 1).
struct ActiveForceLengthCurve {
  double widthScale = 1.0;

  template <class T>
  T operator()(const T& normFiberLength) const {
    using std::exp;
    const T x = (normFiberLength - 1.0) / widthScale + 1.0;
    T sum = 0.0;
    for (const auto& b : kActiveB) {
      const T q = (x - b[1]) / (b[2] + b[3] * x);
      sum += b[0] * exp(-0.5 * (q * q));
    }
    return sum;
  }
  /// The hot path (value, d/dl̃M, d²/dl̃M² by hand): per Gaussian, with u = x − b2,
  /// w = b3 + b4·x, q = u/w, E = b1·exp(−q²/2):
  ///   q' = (b3 + b4·b2)/w², q'' = −2·b4·q'/w, E' = −E·q·q', E'' = E·((q² − 1)·q'² − q·q''),
  /// and dx/dl̃M = 1/w_scale.
  Dual2<1> operator()(const Dual2<1>& normFiberLength) const {
    const double x = (normFiberLength.v - 1.0) / widthScale + 1.0;
    double f = 0.0, d1 = 0.0, d2 = 0.0;
    for (const auto& b : kActiveB) {
      const double w = b[2] + b[3] * x, q = (x - b[1]) / w;
      const double q1 = (b[2] + b[3] * b[1]) / (w * w), q2 = -2.0 * b[3] * q1 / w;
      const double E = b[0] * std::exp(-0.5 * (q * q));
      f += E;
      d1 -= E * q * q1;
      d2 += E * ((q * q - 1.0) * q1 * q1 - q * q2);
    }
    const double s = 1.0 / widthScale;
    Dual2<1> r(f);
    r.g[0] = d1 * s * normFiberLength.g[0];
    r.h[0] =
        d1 * s * normFiberLength.h[0] + d2 * s * s * normFiberLength.g[0] * normFiberLength.g[0];
    return r;
  }
};

/// f_PE with strain e0 (OpenSim's passive_fiber_strain_at_one_norm_force); identically zero
/// when `ignore` (ignore_passive_fiber_force).
struct PassiveForceLengthCurve {
  PassiveForceLengthCurve() : PassiveForceLengthCurve(0.6, false) {}
  PassiveForceLengthCurve(double strainAtOneNormForce, bool ignore)
      : e0_(strainAtOneNormForce), ignore_(ignore) {
    // Same operation order as operator(), so that f_PE(l̃min) is exactly 0.
    offset_ = std::exp((kPassiveStiffness / e0_) * (kMinNormFiberLength - 1.0));
    invDenominator_ = 1.0 / (std::exp(kPassiveStiffness) - offset_);
  }

  template <class T>
  T operator()(const T& normFiberLength) const {
    using std::exp;
    if (ignore_) return T(0.0);
    return (exp((kPassiveStiffness / e0_) * (normFiberLength - 1.0)) - offset_) * invDenominator_;
  }
  double getStrainAtOneNormForce() const { return e0_; }
  bool isIgnored() const { return ignore_; }

 private:
  double e0_, offset_ = 0.0, invDenominator_ = 0.0;
  bool ignore_;
};

/// f_V(ṽ), increasing, f_V(−1) = 0, f_V(0) = 1, f_V(1) ≈ 1.794.
template <class T>
T forceVelocity(const T& normFiberVelocity) {
  using std::asinh;
  return kForceVelocityD1 * asinh(kForceVelocityD2 * normFiberVelocity + kForceVelocityD3) +
         kForceVelocityD4;
}

/// ṽ(f_V), the inverse of forceVelocity.
template <class T>
T forceVelocityInverse(const T& forceVelocityMultiplier) {
  using std::sinh;
  return (sinh((forceVelocityMultiplier - kForceVelocityD4) / kForceVelocityD1) -
          kForceVelocityD3) /
         kForceVelocityD2;
}

/// f_T with strain εT0 (OpenSim's tendon_strain_at_one_norm_force).
struct TendonForceLengthCurve {
  TendonForceLengthCurve() : TendonForceLengthCurve(0.049) {}
  explicit TendonForceLengthCurve(double strainAtOneNormForce)
      : strain_(strainAtOneNormForce),
        kT_(std::log((1.0 + kTendonC3) / kTendonC1) / (1.0 + strainAtOneNormForce - kTendonC2)) {}

  template <class T>
  T operator()(const T& normTendonLength) const {
    using std::exp;
    return kTendonC1 * exp(kT_ * (normTendonLength - kTendonC2)) - kTendonC3;
  }
  /// l̃T(F̃T).
  template <class T>
  T inverse(const T& normTendonForce) const {
    using std::log;
    return log((normTendonForce + kTendonC3) / kTendonC1) / kT_ + kTendonC2;
  }
  /// kT (≈ 36.5665 at εT0 = 0.049).
  double getStiffness() const { return kT_; }
  double getStrainAtOneNormForce() const { return strain_; }

 private:
  double strain_, kT_;
};

/// Value, first and second derivative of a curve at x.
struct CurvePoint {
  double value, first, second;
};
template <class Curve>
CurvePoint calcCurveDerivatives(const Curve& curve, double x) {
  const Dual2<1> y = curve(Dual2<1>::variable(x, 0));
  return {y.v, y.g[0], y.h[0]};
}

}  // namespace dgf
}  // namespace musco
