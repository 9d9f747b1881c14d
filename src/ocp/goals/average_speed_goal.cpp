#include "ocp/goals/average_speed_goal.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"

namespace musco {

AverageSpeedGoal::AverageSpeedGoal(std::string name, int numPointVariables, int value, double speed,
                                   double initialTime, int finalTimeColumn, double finalTime)
    : OcpFunction(std::move(name), 2 * numPointVariables, 1),
      initial_(value),
      final_(numPointVariables + value),
      time_(finalTimeColumn >= 0 ? numPointVariables + finalTimeColumn : -1),
      speed_(speed),
      t0_(initialTime),
      tf_(finalTime) {
  if (value < 0 || value >= numPointVariables || finalTimeColumn >= numPointVariables ||
      finalTimeColumn == value)
    throw Error(fmt::format("average speed goal '{}': a column is out of range", getName()));
  if (time_ < 0 && !(finalTime > initialTime))
    throw Error(
        fmt::format("average speed goal '{}': the final time must exceed the initial", getName()));
  if (time_ < 0) {
    setSparsity({{0, initial_}, {0, final_}}, {});
  } else {
    // Lower triangle: T's column is the parameter's, after q's in both halves.
    setSparsity({{0, initial_}, {0, final_}, {0, time_}},
                {{std::max(time_, initial_), std::min(time_, initial_)},
                 {std::max(time_, final_), std::min(time_, final_)},
                 {time_, time_}});
  }
}

void AverageSpeedGoal::calc(const PointContext&, const double* z, double* values) const {
  values[0] = (z[final_] - z[initial_]) / duration(z) - speed_;
}

void AverageSpeedGoal::calcJacobian(const PointContext&, const double* z, double* jacobian) const {
  const double D = duration(z);
  jacobian[0] = -1.0 / D;
  jacobian[1] = 1.0 / D;
  if (time_ >= 0) jacobian[2] = -(z[final_] - z[initial_]) / (D * D);
}

void AverageSpeedGoal::calcHessian(const PointContext&, const double* z, const double* weights,
                                   double* hessian) const {
  if (time_ < 0) return;
  const double D = duration(z), w = weights[0];
  hessian[0] = w / (D * D);
  hessian[1] = -w / (D * D);
  hessian[2] = w * 2 * (z[final_] - z[initial_]) / (D * D * D);
}

}  // namespace musco
