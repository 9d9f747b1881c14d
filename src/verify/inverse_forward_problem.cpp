#include "verify/inverse_forward_problem.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "model/kinematics_prescription.hpp"

namespace musco {
namespace {

/// The prescribed kinematics restricted to the balanced coordinates.
class PrescribedReference final : public ForwardReference {
 public:
  PrescribedReference(const PrescribedKinematics& kinematics, std::vector<int> coordinates)
      : kinematics_(kinematics), coordinates_(std::move(coordinates)) {}

  void calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u) const override {
    Eigen::VectorXd udot;
    calc(t, q, u, udot);
  }
  void calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u, Eigen::VectorXd& udot) const {
    kinematics_.calc(t, q_, u_, udot_);
    const Eigen::Index E = static_cast<Eigen::Index>(coordinates_.size());
    q.resize(E);
    u.resize(E);
    udot.resize(E);
    for (Eigen::Index e = 0; e < E; ++e) {
      q[e] = q_[coordinates_[e]];
      u[e] = u_[coordinates_[e]];
      udot[e] = udot_[coordinates_[e]];
    }
  }

 private:
  const PrescribedKinematics& kinematics_;
  std::vector<int> coordinates_;
  mutable Eigen::VectorXd q_, u_, udot_;  // the simulation is single-threaded
};

}  // namespace

ForwardProblem makeInverseForwardProblem(const InverseCase& c, const Eigen::MatrixXd& Z) {
  const MuscleRedundancyProblem& problem = *c.problem;
  const MuscleRedundancyData& d = problem.getData();
  const MuscleLayout& layout = problem.getLayout();
  const int G = d.numGridPoints(), E = d.numCoordinates();
  if (Z.rows() != G || Z.cols() != layout.numPointVariables())
    throw Error(
        fmt::format("forward simulation: the trajectory is {} × {}, the problem needs {} × {}",
                    Z.rows(), Z.cols(), G, layout.numPointVariables()));
  ForwardProblem p;
  p.spec = &c.spec;
  p.model = c.model.get();
  p.loads = c.loads.get();
  p.geometry = c.geometry.get();
  p.coordinates = d.coordinateIndices;
  p.coordinateNames = d.coordinateNames;
  p.valueNames = d.coordinateNames;  // drift of q only, keyed by coordinate name
  Eigen::VectorXd q, u, udot;
  c.kinematics->calc(d.times.front(), q, u, udot);
  p.lockedValues = q;  // the locked coordinates' values (other entries unused)

  const std::vector<DeGrooteFregly2016Muscle>& muscles = problem.getMuscles();
  const int M = static_cast<int>(muscles.size());
  const int A = static_cast<int>(layout.actuatorColumns.size());
  p.times = d.times;
  p.scheme = c.transcriptionOptions.scheme;
  p.excitations.resize(G, M);
  p.activations.resize(G, M);
  p.normTendonForces = Eigen::MatrixXd::Zero(G, M);
  for (int m = 0; m < M; ++m) {
    const MuscleColumns& col = layout.muscles[m];
    p.muscles.push_back(
        {c.muscleIndices[m], &muscles[m], col.activationIsState, col.normTendonForce >= 0});
    p.excitations.col(m) = Z.col(col.excitation);
    p.activations.col(m) = Z.col(col.activation);
    if (col.normTendonForce >= 0) p.normTendonForces.col(m) = Z.col(col.normTendonForce);
  }
  p.actuators = c.actuatorIndices;
  p.actuatorControls.resize(G, A);
  for (int a = 0; a < A; ++a) p.actuatorControls.col(a) = Z.col(layout.actuatorColumns[a]);

  auto reference = std::make_shared<PrescribedReference>(*c.kinematics, d.coordinateIndices);
  reference->calc(d.times.front(), p.initialQ, p.initialU);
  p.referenceAccelerations.resize(G, E);
  Eigen::VectorXd qk, uk, udotk;
  for (int k = 0; k < G; ++k) {
    reference->calc(d.times[k], qk, uk, udotk);
    p.referenceAccelerations.row(k) = udotk.transpose();
  }
  p.reference = std::move(reference);
  return p;
}

}  // namespace musco
