#include "muscle/degroote_fregly_muscle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

using D1 = Dual2<1>;
using D2 = Dual2<2>;

void require(bool ok, const DeGrooteFregly2016Parameters& p, const char* what, double value) {
  if (!ok) throw InputError(fmt::format("muscle '{}': {} (got {})", p.name, what, value));
}

// df_V/dṽ.
double forceVelocitySlope(double v) {
  const double u = dgf::kForceVelocityD2 * v + dgf::kForceVelocityD3;
  return dgf::kForceVelocityD1 * dgf::kForceVelocityD2 / std::sqrt(u * u + 1.0);
}

}  // namespace

DeGrooteFregly2016Muscle::DeGrooteFregly2016Muscle(const DeGrooteFregly2016Parameters& p)
    : p_(p),
      activation_(p.activationTimeConstant, p.deactivationTimeConstant,
                  p.activationDynamicsSmoothing, p.name),
      active_{p.activeForceWidthScale},
      passive_(p.passiveFiberStrainAtOneNormForce, p.ignorePassiveFiberForce),
      tendon_(p.tendonStrainAtOneNormForce) {
  // Upper and lower bounds far outside any muscle: beyond them the normalized quantities
  // overflow and Ipopt stops on Invalid_Number_Detected (Fmax 1e300, l_opt 1e-300).
  require(p.maxIsometricForce > 0 && p.maxIsometricForce <= 1e6, p,
          "max_isometric_force must lie in (0, 1e6] N", p.maxIsometricForce);
  require(p.optimalFiberLength >= 1e-4 && p.optimalFiberLength <= 10, p,
          "optimal_fiber_length must lie in [1e-4, 10] m", p.optimalFiberLength);
  require(p.tendonSlackLength > 0, p, "tendon_slack_length must be > 0", p.tendonSlackLength);
  require(p.pennationAngleAtOptimal >= 0 && p.pennationAngleAtOptimal < 0.5 * M_PI, p,
          "pennation_angle_at_optimal must lie in [0, pi/2)", p.pennationAngleAtOptimal);
  require(p.maxContractionVelocity > 0, p, "max_contraction_velocity must be > 0",
          p.maxContractionVelocity);
  require(p.tendonStrainAtOneNormForce > 0, p, "tendon_strain_at_one_norm_force must be > 0",
          p.tendonStrainAtOneNormForce);
  require(p.passiveFiberStrainAtOneNormForce > 0, p,
          "passive_fiber_strain_at_one_norm_force must be > 0", p.passiveFiberStrainAtOneNormForce);
  require(p.activeForceWidthScale >= 1, p, "active_force_width_scale must be >= 1",
          p.activeForceWidthScale);
  require(p.fiberDamping >= 0, p, "fiber_damping must be >= 0", p.fiberDamping);
  require(p.minControl <= p.maxControl, p, "min_control must not exceed max_control", p.minControl);
  fiberWidth_ = p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal);
  invMaxFiberVelocity_ = 1.0 / (p.maxContractionVelocity * p.optimalFiberLength);
}

template <class T>
DeGrooteFregly2016Muscle::LengthState<T> DeGrooteFregly2016Muscle::calcLengthState(
    double lMT, const T& tendonLength) const {
  using std::sqrt;
  const T along = lMT - tendonLength;
  const T fiberLength = sqrt(along * along + fiberWidth_ * fiberWidth_);
  const T normFiberLength = fiberLength / p_.optimalFiberLength;
  return {along / fiberLength, active_(normFiberLength), passive_(normFiberLength), fiberLength};
}

template <class T>
DeGrooteFregly2016Muscle::FiberForceTerms<T> DeGrooteFregly2016Muscle::calcFiberForceTerms(
    double vMT, const T& x, const T& zeta, const T& cosPennation, const T& activeAlongTendon,
    const T& passiveAlongTendon) const {
  const T tendonVelocity =
      (p_.tendonSlackLength / tendon_.getStiffness()) * zeta / (x + dgf::kTendonC3);
  const T normFiberVelocity = (vMT - tendonVelocity) * cosPennation * invMaxFiberVelocity_;
  return {activeAlongTendon * dgf::forceVelocity(normFiberVelocity),
          passiveAlongTendon + p_.fiberDamping * normFiberVelocity * cosPennation};
}

double DeGrooteFregly2016Muscle::calcEquilibriumResidual(double lMT, double vMT, double a, double x,
                                                         double zeta) const {
  const LengthState<double> s = calcLengthState(lMT, p_.tendonSlackLength * tendon_.inverse(x));
  const FiberForceTerms<double> f =
      calcFiberForceTerms(vMT, x, zeta, s.cosPennation, s.activeForceLength * s.cosPennation,
                          s.passiveForce * s.cosPennation);
  return x - a * f.active - f.other;
}

void DeGrooteFregly2016Muscle::calcEquilibriumResidualWithPartials(double lMT, double vMT, double a,
                                                                   double x, double zeta,
                                                                   double& residual,
                                                                   Eigen::Vector3d& gradient,
                                                                   Eigen::Matrix3d& hessian) const {
  // R = x − a·W(x, ζ) − V(x, ζ) is affine in a, so W and V need duals in (x, ζ) only, and
  // the length quantities, functions of x alone, one-variable duals lifted into (x, ζ):
  //   ∂R/∂a = −W, ∂R/∂(x, ζ) = (1, 0) − a·∇W − ∇V,
  //   ∂²R/∂a² = 0, ∂²R/∂a∂(x, ζ) = −∇W, ∂²R/∂(x, ζ)² = −a·∇²W − ∇²V.
  const LengthState<D1> s =
      calcLengthState(lMT, p_.tendonSlackLength * tendon_.inverse(D1::variable(x, 0)));
  const FiberForceTerms<D2> f = calcFiberForceTerms(
      vMT, D2::variable(x, 0), D2::variable(zeta, 1), lift<2>(s.cosPennation, 0),
      lift<2>(s.activeForceLength * s.cosPennation, 0),
      lift<2>(s.passiveForce * s.cosPennation, 0));
  const D2& W = f.active;
  const D2& V = f.other;
  residual = x - a * W.v - V.v;
  gradient << -W.v, 1.0 - a * W.g[0] - V.g[0], -a * W.g[1] - V.g[1];
  hessian(0, 0) = 0.0;
  for (int i = 0; i < 2; ++i) {
    hessian(0, i + 1) = hessian(i + 1, 0) = -W.g[i];
    for (int j = 0; j < 2; ++j) hessian(i + 1, j + 1) = -a * W.hess(i, j) - V.hess(i, j);
  }
}

double DeGrooteFregly2016Muscle::calcEquilibriumNormTendonForce(double lMT, double vMT,
                                                                double a) const {
  auto R = [&](double x) { return calcEquilibriumResidual(lMT, vMT, a, x, 0.0); };
  double lo = dgf::kMinNormTendonForce, hi = dgf::kMaxNormTendonForce;
  double rlo = R(lo);
  const double rhi = R(hi);
  if (rlo == 0.0) return lo;
  if (rhi == 0.0) return hi;
  if (!((rlo < 0.0 && rhi > 0.0) || (rlo > 0.0 && rhi < 0.0)))
    throw Error(fmt::format(
        "muscle '{}': no tendon-force equilibrium on [0, 5]: residual {} at 0 and {} at 5 "
        "(lMT = {} m, vMT = {} m/s, activation = {})",
        p_.name, rlo, rhi, lMT, vMT, a));
  while (hi - lo > 1e-10) {
    const double mid = 0.5 * (lo + hi);
    const double rmid = R(mid);
    if (rmid == 0.0) return mid;
    if ((rmid > 0.0) == (rlo > 0.0)) {
      lo = mid;
      rlo = rmid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

RigidTendonForce DeGrooteFregly2016Muscle::calcRigidTendonForceCoefficients(double lMT,
                                                                            double vMT) const {
  const LengthState<double> s = calcLengthState(lMT, p_.tendonSlackLength);
  const double v = vMT * s.cosPennation * invMaxFiberVelocity_;
  const double scale = p_.maxIsometricForce * s.cosPennation;
  return {scale * s.activeForceLength * dgf::forceVelocity(v),
          scale * (s.passiveForce + p_.fiberDamping * v)};
}

double DeGrooteFregly2016Muscle::solveExplicitNormFiberVelocity(double A, double C,
                                                                bool& atBound) const {
  // g(ṽ) = A·f_V(ṽ) + β·ṽ − C is nondecreasing (A ≥ 0, f_V' > 0, β ≥ 0).
  constexpr double B = kExplicitVelocityBound;
  const double beta = p_.fiberDamping;
  atBound = false;
  if (beta == 0.0 && A > 1e-3) {
    const double v = dgf::forceVelocityInverse(C / A);
    if (v >= -B && v <= B) return v;
    atBound = true;
    return v > 0 ? B : -B;  // ±inf after sinh overflow lands here too
  }
  auto g = [&](double v) { return A * dgf::forceVelocity(v) + beta * v - C; };
  double lo = -B, hi = B;
  if (g(lo) >= 0.0) {
    atBound = true;
    return lo;
  }
  if (g(hi) <= 0.0) {
    atBound = true;
    return hi;
  }
  double v = 0.0;
  for (int iter = 0; iter < 200; ++iter) {
    const double gv = g(v);
    if (gv == 0.0) return v;
    if (gv < 0.0)
      lo = v;
    else
      hi = v;
    const double slope = A * forceVelocitySlope(v) + beta;
    double next = v - gv / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
    if (std::abs(next - v) <= 1e-14 * (1.0 + std::abs(v)) || hi - lo <= 1e-14) return next;
    v = next;
  }
  return v;
}

ExplicitTendonDynamics DeGrooteFregly2016Muscle::calcExplicitTendonDynamics(double lMT, double vMT,
                                                                            double a,
                                                                            double x) const {
  const LengthState<D1> s1 =
      calcLengthState(lMT, p_.tendonSlackLength * tendon_.inverse(D1::variable(x, 0)));
  ExplicitTendonDynamics out{};
  out.normFiberVelocity = solveExplicitNormFiberVelocity(
      a * s1.activeForceLength.v, x / s1.cosPennation.v - s1.passiveForce.v, out.velocityAtBound);

  // Variables (a, x). ṽM(a, x) by the implicit function theorem on g(ṽ; a, x) = 0:
  // ∇ṽ = −∇g / (∂g/∂ṽ).
  const D2 a2 = D2::variable(a, 0), x2 = D2::variable(x, 1);
  const D2 cos2 = lift<2>(s1.cosPennation, 1), fL2 = lift<2>(s1.activeForceLength, 1),
           fPE2 = lift<2>(s1.passiveForce, 1);
  const double v0 = out.normFiberVelocity;
  D2 v(v0);
  if (!out.velocityAtBound) {
    const D2 g = a2 * fL2 * dgf::forceVelocity(v0) + fPE2 + p_.fiberDamping * v0 - x2 / cos2;
    const double gv = a * s1.activeForceLength.v * forceVelocitySlope(v0) + p_.fiberDamping;
    v.g[0] = -g.g[0] / gv;
    v.g[1] = -g.g[1] / gv;
  }
  const D2 fiberVelocityAlongTendon = v * (1.0 / invMaxFiberVelocity_) / cos2;
  const D2 dx = tendon_.getStiffness() * (x2 + dgf::kTendonC3) * (vMT - fiberVelocityAlongTendon) *
                (1.0 / p_.tendonSlackLength);
  out.normTendonForceDerivative = dx.v;
  out.partialActivation = dx.g[0];
  out.partialNormTendonForce = dx.g[1];
  return out;
}

DeGrooteFregly2016Outputs DeGrooteFregly2016Muscle::fillOutputs(
    double lMT, double vMT, double a, double tendonLength, double tendonVelocity,
    const LengthState<double>& s) const {
  DeGrooteFregly2016Outputs o{};
  const double Fmax = p_.maxIsometricForce;
  o.tendonLength = tendonLength;
  o.tendonVelocity = tendonVelocity;
  o.fiberLength = s.fiberLength;
  o.normFiberLength = s.fiberLength / p_.optimalFiberLength;
  o.cosPennationAngle = s.cosPennation;
  o.pennationAngle = std::atan2(fiberWidth_, lMT - tendonLength);
  o.fiberVelocity = (vMT - tendonVelocity) * s.cosPennation;
  o.normFiberVelocity = o.fiberVelocity * invMaxFiberVelocity_;
  o.activeForceLengthMultiplier = s.activeForceLength;
  o.forceVelocityMultiplier = dgf::forceVelocity(o.normFiberVelocity);
  o.passiveForceMultiplier = s.passiveForce;
  o.activeFiberForceAlongTendon =
      Fmax * a * s.activeForceLength * o.forceVelocityMultiplier * s.cosPennation;
  o.passiveElasticFiberForceAlongTendon = Fmax * s.passiveForce * s.cosPennation;
  o.dampingFiberForceAlongTendon = Fmax * p_.fiberDamping * o.normFiberVelocity * s.cosPennation;
  o.passiveFiberForceAlongTendon =
      o.passiveElasticFiberForceAlongTendon + o.dampingFiberForceAlongTendon;
  return o;
}

DeGrooteFregly2016Outputs DeGrooteFregly2016Muscle::calcOutputs(double lMT, double vMT, double a,
                                                                double x, double zeta) const {
  const double lT = p_.tendonSlackLength * tendon_.inverse(x);
  const double vT = (p_.tendonSlackLength / tendon_.getStiffness()) * zeta / (x + dgf::kTendonC3);
  DeGrooteFregly2016Outputs o = fillOutputs(lMT, vMT, a, lT, vT, calcLengthState(lMT, lT));
  o.normTendonForce = x;
  o.tendonForce = p_.maxIsometricForce * x;
  o.equilibriumResidual = calcEquilibriumResidual(lMT, vMT, a, x, zeta);
  return o;
}

DeGrooteFregly2016Outputs DeGrooteFregly2016Muscle::calcRigidTendonOutputs(double lMT, double vMT,
                                                                           double a) const {
  const double lT = p_.tendonSlackLength;
  DeGrooteFregly2016Outputs o = fillOutputs(lMT, vMT, a, lT, 0.0, calcLengthState(lMT, lT));
  o.tendonForce = o.activeFiberForceAlongTendon + o.passiveFiberForceAlongTendon;
  o.normTendonForce = o.tendonForce / p_.maxIsometricForce;
  o.equilibriumResidual = 0.0;
  return o;
}

}  // namespace musco
