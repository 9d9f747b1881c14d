#include "muscle/degroote_fregly_parameter_partials.hpp"

#include <cmath>

namespace musco {
namespace {

/// (a f_L f_V + f_PE + β ṽM) cos α for tendon length lT and velocity vT, lopt = λo lopt₀.
template <class T>
T fiberForceAlongTendon(const DeGrooteFregly2016Muscle& m, double lMT, double vMT, const T& a,
                        const T& optimalFiberLength, const T& tendonLength,
                        const T& tendonVelocity) {
  using std::sqrt;
  const DeGrooteFregly2016Parameters& p = m.getParameters();
  const double sinPennation = std::sin(p.pennationAngleAtOptimal);
  const T width = optimalFiberLength * sinPennation;
  const T along = lMT - tendonLength;
  const T fiberLength = sqrt(along * along + width * width);
  const T cosPennation = along / fiberLength;
  const T normFiberLength = fiberLength / optimalFiberLength;
  const T normFiberVelocity =
      (vMT - tendonVelocity) * cosPennation / (p.maxContractionVelocity * optimalFiberLength);
  const T active = m.getActiveForceLengthCurve()(normFiberLength);
  const T passive = m.getPassiveForceLengthCurve()(normFiberLength);
  return (a * active * dgf::forceVelocity(normFiberVelocity) + passive +
          p.fiberDamping * normFiberVelocity) *
         cosPennation;
}

/// Value, gradient and Hessian of a Dual2 into a partials struct.
template <int N, class Partials>
Partials partialsOf(const Dual2<N>& d) {
  Partials out;
  out.value = d.v;
  for (int i = 0; i < N; ++i) {
    out.gradient[i] = d.g[i];
    for (int j = 0; j < N; ++j) out.hessian(i, j) = d.hess(i, j);
  }
  return out;
}

}  // namespace

MuscleParameterValues nominalParameterValues(const DeGrooteFregly2016Muscle& muscle) {
  return {1.0, 1.0, muscle.getTendonForceLengthCurve().getStiffness()};
}

CompliantResidualPartials calcEquilibriumResidualParameterPartials(
    const DeGrooteFregly2016Muscle& m, double lMT, double vMT, double a, double x, double zeta,
    const MuscleParameterValues& theta) {
  using D = Dual2<6>;
  using std::log;
  const DeGrooteFregly2016Parameters& p = m.getParameters();
  const D A = D::variable(a, 0), X = D::variable(x, 1), Z = D::variable(zeta, 2);
  const D lopt = D::variable(theta.optimalFiberLengthScale, 3) * p.optimalFiberLength;
  const D lTs = D::variable(theta.tendonSlackLengthScale, 4) * p.tendonSlackLength;
  const D kT = D::variable(theta.tendonStiffness, 5);
  const D normTendonLength = log((X + dgf::kTendonC3) / dgf::kTendonC1) / kT + dgf::kTendonC2;
  const D tendonVelocity = lTs * Z / (kT * (X + dgf::kTendonC3));
  const D R =
      X - fiberForceAlongTendon(m, lMT, vMT, A, lopt, lTs * normTendonLength, tendonVelocity);
  return partialsOf<6, CompliantResidualPartials>(R);
}

RigidForcePartials calcRigidNormTendonForceParameterPartials(const DeGrooteFregly2016Muscle& m,
                                                             double lMT, double vMT, double a,
                                                             const MuscleParameterValues& theta) {
  using D = Dual2<3>;
  const DeGrooteFregly2016Parameters& p = m.getParameters();
  const D A = D::variable(a, 0);
  const D lopt = D::variable(theta.optimalFiberLengthScale, 1) * p.optimalFiberLength;
  const D lTs = D::variable(theta.tendonSlackLengthScale, 2) * p.tendonSlackLength;
  const D F = fiberForceAlongTendon(m, lMT, vMT, A, lopt, lTs, D(0.0));
  return partialsOf<3, RigidForcePartials>(F);
}

FiberLengthPartials calcFiberLengthParameterPartials(const DeGrooteFregly2016Muscle& m, double lMT,
                                                     double x, const MuscleParameterValues& theta) {
  using D = Dual2<4>;
  using std::log;
  using std::sqrt;
  const DeGrooteFregly2016Parameters& p = m.getParameters();
  const D X = D::variable(x, 0);
  const D lopt = D::variable(theta.optimalFiberLengthScale, 1) * p.optimalFiberLength;
  const D lTs = D::variable(theta.tendonSlackLengthScale, 2) * p.tendonSlackLength;
  const D kT = D::variable(theta.tendonStiffness, 3);
  const D tendonLength = lTs * (log((X + dgf::kTendonC3) / dgf::kTendonC1) / kT + dgf::kTendonC2);
  const D along = lMT - tendonLength;
  const D width = lopt * std::sin(p.pennationAngleAtOptimal);
  return partialsOf<4, FiberLengthPartials>(sqrt(along * along + width * width));
}

}  // namespace musco
