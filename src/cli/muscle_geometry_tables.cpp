#include "cli/muscle_geometry_tables.hpp"

#include "common/error.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco::cli {

MuscleGeometryTables makeMuscleGeometryTables(const ModelSpec& spec, const Table& coordinates,
                                              const CoordinatesOptions& o,
                                              const std::string& definition,
                                              const std::string& definitionOption, bool withArms) {
  if (definition != "derivative" && definition != "opensim")
    throw InputError(definitionOption + " " + definition + ": expected derivative or opensim");
  const bool opensim = definition == "opensim";
  const SimbodyModel model(spec);
  const MuscleGeometry geometry(
      spec, opensim ? MomentArmDefinition::UnitTension : MomentArmDefinition::LengthDerivative);
  if (geometry.numMuscles() == 0)
    throw InputError(o.model, 0, "the model has no muscles (expected at least one)");
  const PrescribedKinematics kinematics = prescribeCoordinates(coordinates, spec, o);
  const int nf = static_cast<int>(coordinates.time.size());
  const int nc = kinematics.numCoordinates();
  Eigen::MatrixXd q(nf, nc), u(nf, nc);
  Eigen::VectorXd qi, ui, udot;
  for (int i = 0; i < nf; ++i) {
    kinematics.calc(coordinates.time[i], qi, ui, udot);
    q.row(i) = qi.transpose();
    u.row(i) = ui.transpose();
  }
  const MuscleGeometryFrames g =
      calcMuscleGeometry(model, geometry, coordinates.time, q, u, withArms);

  MuscleGeometryTables t;
  t.numCoordinates = nc;
  t.lengths.name = "muscle-tendon lengths";
  t.lengths.time = coordinates.time;
  t.lengths.data = g.length;
  for (const MuscleSpec& m : spec.muscles)
    t.lengths.labels.push_back("/forceset/" + m.name + "|length");
  if (!withArms) return t;
  Table& arms = t.momentArms;
  arms.name = opensim ? "moment arms (OpenSim computeMomentArm)" : "moment arms (-dlMT/dq)";
  arms.time = coordinates.time;
  arms.data.resize(nf, static_cast<Eigen::Index>(spec.muscles.size()) * nc);
  for (int m = 0; m < geometry.numMuscles(); ++m)
    for (int k = 0; k < nc; ++k) {
      arms.labels.push_back("/forceset/" + spec.muscles[m].name + "|moment_arm_" +
                            spec.coordinates[k].name);
      arms.data.col(static_cast<Eigen::Index>(m) * nc + k) = g.momentArms[m].col(k);
    }
  return t;
}

}  // namespace musco::cli
