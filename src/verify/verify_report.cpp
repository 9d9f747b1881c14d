#include "verify/verify_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

void checkGrid(const MuscleRedundancyData& d, const TranscriptionOptions& transcription) {
  const std::vector<double> expected = gridTimes(transcription, d.times.front(), d.times.back());
  bool same = expected.size() == d.times.size();
  for (size_t k = 0; same && k < expected.size(); ++k)
    same = std::abs(expected[k] - d.times[k]) <= 1e-9 * (1 + std::abs(expected[k]));
  if (!same)
    throw Error(fmt::format(
        "verify: the problem's {} grid times are not the {} grid of these transcription options "
        "({} points)",
        d.times.size(), toString(transcription.scheme), expected.size()));
}

}  // namespace

VerifyReport verifySolution(const MuscleRedundancyProblem& problem,
                            const Eigen::MatrixXd& trajectory,
                            const TranscriptionOptions& transcription,
                            const VerifyOptions& options) {
  const MuscleRedundancyData& d = problem.getData();
  checkGrid(d, transcription);
  VerifyReport r;
  r.scheme = transcription.scheme;
  r.times = d.times;
  for (const DeGrooteFregly2016Muscle& m : problem.getMuscles())
    r.muscleNames.push_back(m.getName());
  r.coordinateNames = d.coordinateNames;
  r.thresholds = options.thresholds;
  r.solution = extractMuscleStates(problem, trajectory);
  r.netForceRms = calcNetForceRms(d);
  r.muscleMomentScale = calcMuscleMomentScale(problem);
  r.solutionJointMomentRms = calcJointMomentRms(problem, trajectory, r.solution);
  auto replay = [&](ReplayIntegrator integrator, MuscleReplay& out, ReplayComparison& errors,
                    Eigen::VectorXd& jointMoments) {
    out = replayMuscles(problem, trajectory, transcription.scheme, integrator, options.tolerances);
    errors = compareMuscleStates(out.states, r.solution);
    jointMoments = calcJointMomentRms(problem, trajectory, out.states);
  };
  r.ranCvodes = options.runCvodes;
  r.ranIdas = options.runIdas;
  if (r.ranCvodes)
    replay(ReplayIntegrator::Cvodes, r.cvodes, r.cvodesErrors, r.cvodesJointMomentRms);
  if (r.ranIdas) replay(ReplayIntegrator::Idas, r.idas, r.idasErrors, r.idasJointMomentRms);
  if (r.ranCvodes && r.ranIdas)
    r.cvodesIdasDifference = compareMuscleStates(r.cvodes.states, r.idas.states);
  evaluateVerdict(r);
  return r;
}

}  // namespace musco
