#include "muscle/rigid_tendon_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "muscle/degroote_fregly_curves.hpp"

namespace musco {

namespace {
const double kSignificantReal = std::pow(std::numeric_limits<double>::epsilon(), 0.875);
}

RigidTendonPennation::RigidTendonPennation(double optimalFiberLength,
                                           double pennationAngleAtOptimal, double maxPennationAngle)
    : optimalPennationAngle(pennationAngleAtOptimal),
      maximumPennationAngle(maxPennationAngle),
      height(optimalFiberLength * std::sin(pennationAngleAtOptimal)) {
  minimumFiberLength = maximumPennationAngle > kSignificantReal
                           ? height / std::sin(maximumPennationAngle)
                           : 0.01 * optimalFiberLength;
  minimumFiberLengthAlongTendon = minimumFiberLength * std::cos(maximumPennationAngle);
}

double RigidTendonPennation::calcFiberLength(double fiberLengthAlongTendon) const {
  if (fiberLengthAlongTendon >= minimumFiberLengthAlongTendon)
    return std::sqrt(height * height + fiberLengthAlongTendon * fiberLengthAlongTendon);
  return minimumFiberLength;
}

double RigidTendonPennation::calcPennationAngle(double fiberLength) const {
  if (!(optimalPennationAngle > std::numeric_limits<double>::epsilon())) return 0.0;
  if (!(fiberLength > minimumFiberLength)) return maximumPennationAngle;
  const double sinPhi = height / fiberLength;
  return sinPhi < std::sin(maximumPennationAngle) ? std::asin(sinPhi) : maximumPennationAngle;
}

RigidTendonActiveForce::RigidTendonActiveForce(const MuscleSpec& muscle)
    : type_(muscle.type),
      maxIsometricForce_(muscle.maxIsometricForce),
      optimalFiberLength_(muscle.optimalFiberLength),
      tendonSlackLength_(muscle.tendonSlackLength),
      maxContractionVelocity_(muscle.maxContractionVelocity),
      pennation_(muscle.optimalFiberLength, muscle.pennationAngleAtOptimal,
                 muscle.maximumPennationAngle),
      minimumFiberLength_(pennation_.minimumFiberLength),
      thelen_(muscle.thelen),
      dgfWidthScale_(muscle.degroote.activeForceWidthScale) {
  if (type_ == MuscleSpec::Type::Millard2012Equilibrium) {
    millard_.emplace(muscle);
    minimumFiberLength_ = std::max(
        kSignificantReal, std::max(muscle.millard.minNormActiveFiberLength * optimalFiberLength_,
                                   pennation_.minimumFiberLength));
  }
}

double RigidTendonActiveForce::calcActiveForceAtFullActivation(double lengthMT,
                                                               double speedMT) const {
  switch (type_) {
    case MuscleSpec::Type::Thelen2003:
      return calcThelen(lengthMT, speedMT);
    case MuscleSpec::Type::Millard2012Equilibrium:
      return calcMillard(lengthMT, speedMT);
    case MuscleSpec::Type::DeGrooteFregly2016:
      return calcDeGrooteFregly(lengthMT, speedMT);
  }
  return 0.0;
}

double RigidTendonActiveForce::calcThelen(double lengthMT, double speedMT) const {
  const double lf = pennation_.calcFiberLength(lengthMT - tendonSlackLength_);
  if (!(lf > pennation_.minimumFiberLength)) return 0.0;
  const double cosPhi = std::cos(pennation_.calcPennationAngle(lf));
  const double vNorm = speedMT * cosPhi / (optimalFiberLength_ * maxContractionVelocity_);
  const double lNorm = std::max(pennation_.minimumFiberLength, lf) / optimalFiberLength_;
  const double fL = calcThelenActiveForceLength(lNorm, thelen_.kShapeActive).value;
  const ThelenForceVelocityParams fvParams{thelen_.af, thelen_.flen, 0.95};
  const double fV = calcThelenForceVelocityInverse(1.0, fL, vNorm, fvParams);
  return maxIsometricForce_ * fL * fV * cosPhi;
}

double RigidTendonActiveForce::calcMillard(double lengthMT, double speedMT) const {
  const double lf = pennation_.calcFiberLength(lengthMT - tendonSlackLength_);
  const double vf = speedMT * std::cos(pennation_.calcPennationAngle(lf));
  if (!(lf > minimumFiberLength_) || std::isnan(vf)) return 0.0;
  const double lNorm = lf / optimalFiberLength_;
  const double vNorm = vf / (optimalFiberLength_ * maxContractionVelocity_);
  const double fL = millard_->activeForceLength.calcValue(lNorm);
  const double fV = millard_->forceVelocity.calcValue(vNorm);
  // OpenSim's bug: the pennation function receives the normalized length (see header).
  return maxIsometricForce_ * fL * fV * std::cos(pennation_.calcPennationAngle(lNorm));
}

double RigidTendonActiveForce::calcDeGrooteFregly(double lengthMT, double speedMT) const {
  const double alongTendon = lengthMT - tendonSlackLength_;
  const double h = pennation_.height;
  const double lM = std::sqrt(alongTendon * alongTendon + h * h);
  const double vM = speedMT * alongTendon / lM;
  const double fL = dgf::ActiveForceLengthCurve{dgfWidthScale_}(lM / optimalFiberLength_);
  const double fV = dgf::forceVelocity(vM / (optimalFiberLength_ * maxContractionVelocity_));
  return maxIsometricForce_ * fL * fV;
}

}  // namespace musco
