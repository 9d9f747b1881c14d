#include "model/coordinate_limit_force.hpp"

#include <cmath>

#include "common/error.hpp"

namespace musco {

double smoothStep(double y0, double y1, double x0, double x1, double x) {
  if (x <= x0) return y0;
  if (x >= x1) return y1;
  const double s = (x - x0) / (x1 - x0);
  return y0 + (y1 - y0) * s * s * s * (10 - 15 * s + 6 * s * s);
}

CoordinateLimitForce::CoordinateLimitForce(const CoordinateLimitForceSpec& spec,
                                           const ModelSpec& model)
    : name_(spec.name), coordinate_(spec.coordinate) {
  if (coordinate_ < 0 || coordinate_ >= static_cast<int>(model.coordinates.size()))
    throw InputError(model.file, "CoordinateLimitForce '" + name_ + "'",
                     "its coordinate is not in the model");
  if (!(spec.transition > 0))
    throw InputError(model.file, "CoordinateLimitForce '" + name_ + "'",
                     "transition must be positive, got " + std::to_string(spec.transition));
  const bool rotational =
      model.coordinates[coordinate_].motionType == CoordinateSpec::MotionType::Rotational;
  const double w = rotational ? M_PI / 180.0 : 1.0;  // user unit → SI
  upperLimit_ = w * spec.upperLimit;
  lowerLimit_ = w * spec.lowerLimit;
  transition_ = w * spec.transition;
  upperStiffness_ = spec.upperStiffness / w;
  lowerStiffness_ = spec.lowerStiffness / w;
  damping_ = spec.damping / w;
}

double CoordinateLimitForce::calcGeneralizedForce(double q, double qdot) const {
  const double up = smoothStep(0, 1, upperLimit_, upperLimit_ + transition_, q);
  const double low = smoothStep(1, 0, lowerLimit_ - transition_, lowerLimit_, q);
  return upperStiffness_ * (upperLimit_ - q) * up + lowerStiffness_ * (lowerLimit_ - q) * low -
         damping_ * qdot * (up + low);
}

}  // namespace musco
