#pragma once
// ForwardProblem: what a forward simulation of a model needs (forward_simulation.hpp), and
// nothing about where the controls came from. The inverse problem builds one from its case and
// solution (inverse_forward_problem.hpp), a `musco solve` solution from its problem file and
// table (solve_forward_problem.hpp); any other producer (track, …) only has to fill this in.
//
//   model        SimbodyModel + its ModelSpec, the muscle geometry (with muscles) and the
//                external loads (optional)
//   coordinates  I, the integrated (independent) coordinates; locked ones hold lockedValues,
//                coupler dependents follow their couplers (model/forward_dynamics.hpp)
//   state        y = [q_I, u_I, a_m (muscles whose activation is a state), F̃T_m (compliant
//                tendons)]: the muscle states are optional per muscle, so a muscle-free model
//                (a `musco solve` pendulum) has y = [q_I, u_I]
//   initial      q_I(t_0), u_I(t_0) and, per muscle state, row 0 of the grid states below
//   controls     e_m(t) and x_a(t) from their values at the grid `times`, interpolated as the
//                transcription `scheme` implies (grid_interpolation.hpp)
//   reference    optional: q_I, u_I at any t (the prescribed kinematics, or a solution's own
//                states); the drift q − q_ref (and u − u_ref when speedNames is given) is
//                measured against it at the grid times, and the PD tracking pulls toward it;
//                muscle states named in ForwardMuscle drift from the producer's grid states
// Units SI (rad or m, rad/s or m/s; controls dimensionless, forces = control × optimal force).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "transcription/mesh.hpp"

namespace musco {

struct ModelSpec;
class SimbodyModel;
class AppliedLoads;
class MuscleGeometry;
class DeGrooteFregly2016Muscle;

/// q_I, u_I of the integrated coordinates at any time of the window.
class ForwardReference {
 public:
  virtual ~ForwardReference() = default;
  virtual void calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u) const = 0;
};

struct ForwardMuscle {
  int geometryIndex = -1;  ///< index in ModelSpec::muscles and MuscleGeometry
  const DeGrooteFregly2016Muscle* muscle = nullptr;
  bool activationIsState = false;  ///< false: a = e(t) (no activation dynamics)
  bool tendonIsState = false;      ///< compliant tendon (explicit F̃T dynamics); false: rigid
  /// Labels of the muscle states' drift from the producer's grid states (activations,
  /// normTendonForces below); empty: not compared (the inverse's muscle replay compares them).
  std::string activationName, tendonForceName;
};

/// The pointed-to objects must outlive the problem and the simulation.
struct ForwardProblem {
  const ModelSpec* spec = nullptr;
  const SimbodyModel* model = nullptr;
  const AppliedLoads* loads = nullptr;       ///< null: none
  const MuscleGeometry* geometry = nullptr;  ///< required when there are muscles
  std::vector<int> coordinates;              ///< ModelSpec indices of I (E)
  Eigen::VectorXd lockedValues;              ///< size numCoordinates: locked coordinates' q
  std::vector<std::string> coordinateNames;  ///< per I: balance and tracking-force labels
  std::vector<std::string> valueNames;       ///< per I: labels of the q drift
  std::vector<std::string> speedNames;       ///< per I, or empty: u drift not reported
  Eigen::VectorXd initialQ, initialU;        ///< size E

  std::vector<ForwardMuscle> muscles;  ///< M
  std::vector<int> actuators;          ///< ModelSpec indices of the non-muscle actuators (A)
  std::vector<double> times;           ///< the control grid (G, increasing)
  Scheme scheme = Scheme::Trapezoidal;
  Eigen::MatrixXd excitations;       ///< G × M
  Eigen::MatrixXd actuatorControls;  ///< G × A
  /// G × M, the producer's muscle states at the grid points: row 0 is the initial state;
  /// columns of muscles without that state are ignored (with the balance check every row is
  /// used).
  Eigen::MatrixXd activations, normTendonForces;

  std::shared_ptr<const ForwardReference> reference;  ///< null: no drift is measured
  /// G × E, u̇_I of the reference at the grid times, or empty. Given, the forward model is
  /// checked against the producer's force balance at every grid point (balance residual).
  Eigen::MatrixXd referenceAccelerations;

  int numCoordinates() const { return static_cast<int>(coordinates.size()); }
};

}  // namespace musco
