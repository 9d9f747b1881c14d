#include "inverse/solution_tables.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"
#include "model/kinematics_prescription.hpp"
#include "muscle/muscle_output_columns.hpp"
#include "nlp/moco_header.hpp"
#include "nlp/solve_result.hpp"

namespace musco {
namespace {

void setTimes(Table& table, const MuscleRedundancyData& data) {
  table.time = data.times;
  table.inDegrees = false;
}

}  // namespace

Table makeSolutionTable(const InverseCase& c, const InverseSolution& s) {
  const MuscleRedundancyData& data = c.problem->getData();
  const OcpProblem& ocp = c.problem->getOcp();
  const ModelSpec& spec = c.spec;
  const int G = data.numGridPoints(), nc = static_cast<int>(spec.coordinates.size());
  const int nx = ocp.numStates(), nu = ocp.numControls(), nv = ocp.numAlgebraic();

  Table t;
  t.name = "musco inverse solution";
  setTimes(t, data);
  for (int j = 0; j < nc; ++j) {
    const std::string path = coordinatePath(spec, j);
    t.labels.push_back(path + "/value");
    t.labels.push_back(path + "/speed");
  }
  for (VariableKind kind : {VariableKind::State, VariableKind::Control, VariableKind::Algebraic,
                            VariableKind::Parameter})
    for (const VariableInfo& v : ocp.getVariables(kind)) t.labels.push_back(v.name);
  const int np = ocp.numParameters();

  t.data.resize(G, t.labels.size());
  Eigen::VectorXd q, u, udot;
  for (int k = 0; k < G; ++k) {
    c.kinematics->calc(data.times[k], q, u, udot);
    for (int j = 0; j < nc; ++j) {
      t.data(k, 2 * j) = q[j];
      t.data(k, 2 * j + 1) = u[j];
    }
    t.data.row(k).tail(nx + nu + nv + np) = s.trajectory.row(k);
  }

  // Parameters (the EMG scale factors) are constant columns, as in `musco solve`'s solutions,
  // and header lines, so that a reader of the header alone sees them.
  t.metadata = makeMocoHeader(s.result, {2 * nc + nx, nu, 0, nv, np});
  const int p0 = ocp.offsetOf(VariableKind::Parameter);
  for (int j = 0; j < np; ++j)
    t.metadata.emplace_back(ocp.getVariables(VariableKind::Parameter)[j].name,
                            fmt::format("{}", s.trajectory(0, p0 + j)));
  return t;
}

Eigen::MatrixXd readSolutionTrajectory(const InverseCase& c, const Table& table) {
  const MuscleRedundancyData& data = c.problem->getData();
  const OcpProblem& ocp = c.problem->getOcp();
  const int G = data.numGridPoints();
  if (table.numRows() != G)
    throw InputError(table.sourceFile, 0,
                     fmt::format("has {} rows but the problem's grid has {} points: a solution of "
                                 "the same window, mesh interval and transcription is expected",
                                 table.numRows(), G));
  for (int k = 0; k < G; ++k)
    if (std::abs(table.time[k] - data.times[k]) > 1e-9)
      throw InputError(table.sourceFile, 0,
                       fmt::format("row {} is at t = {} s but the problem's grid point is at {} s",
                                   k + 1, table.time[k], data.times[k]));
  Eigen::MatrixXd Z(G, ocp.numPointVariables());
  int col = 0;
  for (VariableKind kind : {VariableKind::State, VariableKind::Control, VariableKind::Algebraic,
                            VariableKind::Parameter})
    for (const VariableInfo& v : ocp.getVariables(kind)) Z.col(col++) = table.column(v.name);
  return Z;
}

Table makeOutputsTable(const InverseCase& c, const InverseSolution& s) {
  const MuscleRedundancyData& data = c.problem->getData();
  const MuscleLayout& layout = c.problem->getLayout();
  const auto& muscles = c.problem->getMuscles();
  const auto& actuators = c.problem->getActuators();
  const int G = data.numGridPoints(), M = static_cast<int>(muscles.size());
  const int A = static_cast<int>(actuators.size()), E = data.numCoordinates();
  constexpr int kPerMuscle = static_cast<int>(kMuscleOutputNames.size());
  Table t;
  t.name = "musco inverse outputs";
  setTimes(t, data);
  for (const auto& m : muscles)
    for (const char* o : kMuscleOutputNames)
      t.labels.push_back("/forceset/" + m.getName() + "|" + o);
  for (const auto& a : actuators) t.labels.push_back("/forceset/" + a.name + "|actuation");
  for (const std::string& name : data.coordinateNames) {
    t.labels.push_back(name + "|net_generalized_force");
    t.labels.push_back(name + "|force_balance_residual");
  }
  t.data.resize(G, t.labels.size());
  const Eigen::MatrixXd residuals = calcForceBalanceResiduals(c, s.trajectory);
  for (int k = 0; k < G; ++k) {
    const auto z = s.trajectory.row(k);
    for (int m = 0; m < M; ++m) {
      const MuscleColumns& col = layout.muscles[m];
      const double lMT = data.muscleLengths(k, m), vMT = data.muscleSpeeds(k, m);
      const auto values =
          calcMuscleOutputColumns(muscles[m], lMT, vMT, z[col.activation],
                                  col.normTendonForce >= 0 ? z[col.normTendonForce] : 0,
                                  col.tendonForceDerivative >= 0 ? z[col.tendonForceDerivative] : 0,
                                  col.normTendonForce >= 0);
      for (int j = 0; j < kPerMuscle; ++j) t.data(k, kPerMuscle * m + j) = values[j];
    }
    for (int a = 0; a < A; ++a) {
      const int ai = c.actuatorIndices[a];
      t.data(k, kPerMuscle * M + a) =
          z[layout.actuatorColumns[a]] * c.spec.actuators[ai].optimalForce;
    }
    for (int e = 0; e < E; ++e) {
      t.data(k, kPerMuscle * M + A + 2 * e) = data.netForces(k, e);
      t.data(k, kPerMuscle * M + A + 2 * e + 1) = residuals(k, e);
    }
  }
  return t;
}

}  // namespace musco
