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
  r.solutionJointMomentRms = calcJointMomentRms(problem, trajectory, r.solution);
  if (options.runCvodes) {
    r.ranCvodes = true;
    r.cvodes = replayMuscles(problem, trajectory, transcription.scheme, ReplayIntegrator::Cvodes,
                             options.tolerances);
    r.cvodesErrors = compareMuscleStates(r.cvodes.states, r.solution);
    r.cvodesJointMomentRms = calcJointMomentRms(problem, trajectory, r.cvodes.states);
  }
  if (options.runIdas) {
    r.ranIdas = true;
    r.idas = replayMuscles(problem, trajectory, transcription.scheme, ReplayIntegrator::Idas,
                           options.tolerances);
    r.idasErrors = compareMuscleStates(r.idas.states, r.solution);
    r.idasJointMomentRms = calcJointMomentRms(problem, trajectory, r.idas.states);
  }
  if (r.ranCvodes && r.ranIdas)
    r.cvodesIdasDifference = compareMuscleStates(r.cvodes.states, r.idas.states);
  evaluateVerdict(r);
  return r;
}

}  // namespace musco
