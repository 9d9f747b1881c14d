#include "dynamics/body_mass_parameters.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

BodyMassParameters::BodyMassParameters(const SimbodyModel& model,
                                       const std::vector<int>& independent,
                                       const Eigen::VectorXd& lockedValues,
                                       const AppliedLoads* loads,
                                       std::vector<BodyMassParameter> parameters)
    : parameters_(std::move(parameters)) {
  const ModelSpec& spec = model.spec();
  for (size_t p = 0; p < parameters_.size(); ++p) {
    const int b = parameters_[p].body;
    if (b < 1 || b >= static_cast<int>(spec.bodies.size()))
      throw Error("body mass parameter: body index out of range");
    for (size_t o = 0; o < p; ++o)
      if (parameters_[o].body == b)
        throw Error(fmt::format("body mass parameter: body '{}' twice", spec.bodies[b].name));
    const double m0 = spec.bodies[b].mass;
    if (!(m0 > 0))
      throw Error(fmt::format(
          "body mass parameter: body '{}' has no mass in the model (its mass centre and inertia "
          "per unit mass must be known)",
          spec.bodies[b].name));
    ModelSpec doubled = spec;
    doubled.bodies[b].mass = 2 * m0;
    for (double& i : doubled.bodies[b].inertia) i *= 2;  // about the mass centre: ∝ mass
    reference_.push_back(m0);
    models_.push_back(std::make_shared<const SimbodyModel>(doubled));
    dynamics_.push_back(
        std::make_unique<ForwardDynamics>(*models_.back(), loads, independent, lockedValues));
  }
  resizeBuffers(static_cast<Eigen::Index>(independent.size()));
}

BodyMassParameters::~BodyMassParameters() = default;

void BodyMassParameters::resizeBuffers(Eigen::Index n) {
  direction_.resize(n);
  zero_ = Eigen::VectorXd::Zero(n);
  bias0_.resize(n);
  bias_.resize(n);
  scratch_.resize(n);
}

std::shared_ptr<BodyMassParameters> BodyMassParameters::clone() const {
  std::shared_ptr<BodyMassParameters> c(new BodyMassParameters());
  c->parameters_ = parameters_;
  c->reference_ = reference_;
  c->models_ = models_;
  for (const auto& fd : dynamics_)
    c->dynamics_.push_back(std::make_unique<ForwardDynamics>(
        fd->model(), fd->loads(), fd->independentCoordinates(), fd->lockedValues()));
  c->resizeBuffers(zero_.size());
  return c;
}

void BodyMassParameters::setState(double t, const Eigen::VectorXd& qI, const Eigen::VectorXd& uI) {
  for (auto& fd : dynamics_) fd->setState(t, qI, uI);
}

const Eigen::VectorXd& BodyMassParameters::calcDirection(int p, const Eigen::VectorXd& upsilon,
                                                         const Eigen::VectorXd& reduced) {
  dynamics_[p]->calcReducedInverseDynamics(upsilon, direction_);
  direction_ = (direction_ - reduced) / reference_[p];
  return direction_;
}

void BodyMassParameters::calcAccelerations(ForwardDynamics& reference, const double* z,
                                           const Eigen::VectorXd& Q, Eigen::VectorXd& udot) {
  reference.calcAccelerations(Q, udot);  // builds M_r(m⁰)
  reference.calcReducedInverseDynamics(zero_, bias0_);
  mass_ = reference.reducedMass();
  bias_ = bias0_;
  for (size_t p = 0; p < parameters_.size(); ++p) {
    const double s = (z[parameters_[p].column] - reference_[p]) / reference_[p];
    ForwardDynamics& doubled = *dynamics_[p];
    doubled.calcAccelerations(Q, scratch_);  // builds M_r,p
    mass_ += s * (doubled.reducedMass() - reference.reducedMass());
    doubled.calcReducedInverseDynamics(zero_, scratch_);
    bias_ += s * (scratch_ - bias0_);
  }
  ldlt_.compute(mass_);
  if (ldlt_.info() != Eigen::Success)
    throw Error("body mass parameters: singular mass matrix at these masses");
  udot = Q - bias_;
  ldlt_.solveInPlace(udot);
}

void BodyMassParameters::solveMass(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  x = b;
  ldlt_.solveInPlace(x);
}

}  // namespace musco
