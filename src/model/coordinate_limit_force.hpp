#pragma once
// OpenSim's CoordinateLimitForce (Simulation/Model/CoordinateLimitForce.cpp) as a generalized
// force on its coordinate, N·m (rotational) or N (translational):
//   τ(q, q̇) = K_up (q_up − q) S_up(q) + K_low (q_low − q) S_low(q) − c q̇ (S_up(q) + S_low(q))
// with S_up = Step(0 → 1 over [q_up, q_up + w]), S_low = Step(1 → 0 over [q_low − w, q_low]),
// SimTK::Function::Step's smooth step y0 + (y1 − y0) s³(10 − 15s + 6s²), s = (q − x0)/(x1 − x0)
// clamped to [0, 1]. The file gives limits and transition w in degrees and stiffness in
// N·m/deg, damping in N·m/(deg/s) for a rotational coordinate; they are converted to radians
// here (for a translational coordinate they are SI already).
#include "io/model_spec.hpp"

namespace musco {

class CoordinateLimitForce {
 public:
  /// `spec.coordinate` indexes `model.coordinates`; musco::InputError naming the force if it
  /// does not, or if the transition is not positive.
  CoordinateLimitForce(const CoordinateLimitForceSpec& spec, const ModelSpec& model);

  const std::string& getName() const { return name_; }
  int getCoordinate() const { return coordinate_; }
  /// τ at coordinate value q and speed qdot (SI).
  double calcGeneralizedForce(double q, double qdot) const;

 private:
  std::string name_;
  int coordinate_;
  double upperStiffness_, upperLimit_, lowerStiffness_, lowerLimit_, damping_, transition_;
};

/// SimTK::Function::Step from y0 at x ≤ x0 to y1 at x ≥ x1.
double smoothStep(double y0, double y1, double x0, double x1, double x);

}  // namespace musco
