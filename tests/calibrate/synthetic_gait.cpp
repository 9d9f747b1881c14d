#include "synthetic_gait.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/osim_muscle_property_edit.hpp"
#include "io/table_writer.hpp"

namespace musco::test {
namespace {

const char* const kFiberLengthMuscles[] = {"bifemsh_r"};

std::string source(const std::string& path) { return std::string(MUSCO_SOURCE_DIR) + "/" + path; }

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SyntheticGait build() {
  SyntheticGait s;
  s.folder = std::string(MUSCO_BINARY_DIR) + "/calibrate_synthetic";
  std::filesystem::create_directories(s.folder);
  s.nominalModel = source("models/gait10dof18musc/subject01.osim");
  s.alteredModel = s.folder + "/altered.osim";
  s.actuators = source("examples/gait10dof18musc_reserves_except_right_leg.xml");
  s.truth = {{"soleus_r", {1.15, 0.98}},     {"gastroc_r", {0.85, 1.02}},
             {"vasti_r", {1.15, 0.90}},      {"glut_max_r", {0.85, 1.15}},
             {"hamstrings_r", {1.15, 0.98}}, {"tib_ant_r", {0.85, 1.02}}};
  s.calibrated = {"soleus_r",  "gastroc_r", "vasti_r",     "glut_max_r", "hamstrings_r",
                  "tib_ant_r", "bifemsh_r", "iliopsoas_r", "rect_fem_r"};
  s.trials = {
      {"first", s.folder + "/first_emg.sto", s.folder + "/first_fiber_lengths.sto", 0.62, 1.22},
      {"second", s.folder + "/second_emg.sto", s.folder + "/second_fiber_lengths.sto", 1.22, 1.85}};

  // The altered model: the nominal values from the model's own reader, scaled.
  const std::unique_ptr<InverseCase> nominal =
      prepareInverse(s.trialOptions(0, s.nominalModel, false));
  std::vector<MusclePropertyEdit> edits;
  for (const auto& m : nominal->problem->getMuscles()) {
    const auto it = s.truth.find(m.getName());
    if (it == s.truth.end()) continue;
    edits.push_back({m.getName(), MuscleProperty::OptimalFiberLength,
                     it->second.first * m.getParameters().optimalFiberLength});
    edits.push_back({m.getName(), MuscleProperty::TendonSlackLength,
                     it->second.second * m.getParameters().tendonSlackLength});
  }
  writeFileAtomically(s.alteredModel,
                      editMuscleProperties(readText(s.nominalModel), s.nominalModel, edits));

  // The measured excitations: every muscle's, at the grid times of the trial's own mesh.
  for (int i = 0; i < static_cast<int>(s.trials.size()); ++i) {
    const std::unique_ptr<InverseCase> c = prepareInverse(s.trialOptions(i, s.alteredModel, false));
    const InverseSolution truth = solveInverse(*c);
    if (!truth.result.success)
      throw Error("synthetic truth of trial " + s.trials[i].name + ": " + truth.result.statusText);
    Table emg;
    emg.name = "synthetic_emg";
    emg.dialect = TableDialect::StorageV1;
    emg.time = c->problem->getData().times;
    const auto& muscles = c->problem->getMuscles();
    emg.data.resize(static_cast<Eigen::Index>(emg.time.size()),
                    static_cast<Eigen::Index>(muscles.size()));
    for (size_t m = 0; m < muscles.size(); ++m) {
      emg.labels.push_back(muscles[m].getName());
      emg.data.col(static_cast<Eigen::Index>(m)) =
          truth.trajectory.col(c->problem->getLayout().muscles[m].excitation);
    }
    writeTable(s.trials[i].emg, emg);
    // The measured fiber lengths ("ultrasound") of the muscles in kFiberLengthMuscles.
    Table lengths = emg;
    lengths.name = "synthetic_fiber_lengths";
    lengths.labels.clear();
    lengths.data.resize(emg.data.rows(), 0);
    const MuscleRedundancyData& data = c->problem->getData();
    for (size_t m = 0; m < muscles.size(); ++m) {
      if (std::find(std::begin(kFiberLengthMuscles), std::end(kFiberLengthMuscles),
                    muscles[m].getName()) == std::end(kFiberLengthMuscles))
        continue;
      const MuscleColumns& col = c->problem->getLayout().muscles[m];
      lengths.labels.push_back(muscles[m].getName());
      lengths.data.conservativeResize(Eigen::NoChange, lengths.data.cols() + 1);
      for (Eigen::Index k = 0; k < lengths.data.rows(); ++k)
        lengths.data(k, lengths.data.cols() - 1) =
            muscles[m]
                .calcOutputs(data.muscleLengths(k, m), data.muscleSpeeds(k, m),
                             truth.trajectory(k, col.activation),
                             truth.trajectory(k, col.normTendonForce),
                             truth.trajectory(k, col.tendonForceDerivative))
                .fiberLength;
    }
    writeTable(s.trials[i].fiberLengths, lengths);
  }
  return s;
}

}  // namespace

InverseOptions SyntheticGait::trialOptions(int i, const std::string& model, bool withEmg) const {
  InverseOptions o;
  o.model = model;
  o.kinematics = source("data/gait10dof18musc/subject01_walk_IK.mot");
  o.externalLoads = source("data/gait10dof18musc/subject01_walk_grf.xml");
  o.actuators = actuators;
  o.filterHz = 6;
  o.tendon = TendonChoice::Implicit;
  o.t0 = trials[i].t0;
  o.t1 = trials[i].t1;
  o.meshInterval = (trials[i].t1 - trials[i].t0) / kIntervals;
  o.tolerance = 1e-6;
  o.progress = false;
  if (withEmg) {
    o.emg.file = trials[i].emg;
    o.emg.filterHz = -1;  // the excitations as they are
    o.emg.weight = 1000;
    o.emg.scaleLower = o.emg.scaleUpper = 1;  // exact: no scale to estimate
  }
  return o;
}

const SyntheticGait& syntheticGait() {
  static const SyntheticGait s = build();
  return s;
}

CalibrationSpec syntheticSpec() {
  CalibrationSpec spec;
  spec.muscles = syntheticGait().calibrated;
  spec.estimate[0] = spec.estimate[1] = true;
  spec.estimate[2] = false;
  spec.regularization = 0.001;
  return spec;
}

SyntheticCalibration calibrateSynthetic(const std::string& model, int phases, bool fiberLengths) {
  const SyntheticGait& s = syntheticGait();
  SyntheticCalibration c;
  std::vector<CalibrationTrial> trials;
  for (int i = 0; i < static_cast<int>(s.trials.size()); ++i) {
    c.cases.push_back(prepareInverse(s.trialOptions(i, model, true)));
    trials.push_back(
        {s.trials[i].name, c.cases.back().get(), fiberLengths ? s.trials[i].fiberLengths : ""});
  }
  const CalibrationSpec spec = syntheticSpec();
  c.problem =
      std::make_unique<CalibrationProblem>(trials, phases == 0 ? spec.withParametersFixed() : spec);
  const CalibrationProblem fixed(trials, spec.withParametersFixed());
  c.solution = solveCalibration(*c.problem, phases == 2 ? &fixed : nullptr);
  c.identifiability = assessIdentifiability(*c.problem, c.solution.trajectory);
  return c;
}

}  // namespace musco::test
