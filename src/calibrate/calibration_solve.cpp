#include "calibrate/calibration_solve.hpp"

#include <algorithm>
#include <chrono>

#include "common/error.hpp"
#include "transcription/transcription.hpp"

namespace musco {

CalibrationSolution solveCalibration(const CalibrationProblem& problem,
                                     const CalibrationProblem* fixedParameters,
                                     const IterationCallback& onIteration) {
  const auto start = std::chrono::steady_clock::now();
  const InverseCase& first = problem.getTrial(0);
  TranscriptionOptions options = first.transcriptionOptions;
  options.numIntervals = first.transcription->getMesh().numIntervals;
  CalibrationSolution s;
  IpoptOptions ipopt = muscleRedundancyIpoptOptionsOf(first.options);
  ipopt.onIteration = onIteration;
  Eigen::MatrixXd guess = problem.calcInitialGuess();
  auto finish = [&](const Transcription& solved) {
    s.trajectory = solved.unpackTrajectory(s.result.x.data());
    s.estimates = problem.extractParameters(s.trajectory);
    s.solveSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (fixedParameters) {
    MUSCO_ASSERT(fixedParameters->getOcp().numPointVariables() ==
                 problem.getOcp().numPointVariables());
    std::unique_ptr<Transcription> fixed = createTranscription(fixedParameters->getOcp(), options);
    s.result = solveWithIpopt(*fixed, fixed->packTrajectory(guess), ipopt);
    s.phaseOneIterations = s.result.iterations;
    if (!s.result.success) {  // the trials' own problems fail: report that solve
      finish(*fixed);
      s.transcription = std::move(fixed);
      return s;
    }
    guess = fixed->unpackTrajectory(s.result.x.data());
    // --max-time bounds the whole calibration, not each phase: phase 2 gets what is left (at
    // least a microsecond, so that Ipopt stops at its first check with Maximum_WallTime_Exceeded).
    if (ipopt.maxWallTime > 0) {
      const double spent =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ipopt.maxWallTime = std::max(ipopt.maxWallTime - spent, 1e-6);
    }
  }
  s.transcription = createTranscription(problem.getOcp(), options);
  const Transcription* transcription = s.transcription.get();
  s.result = solveWithIpopt(*transcription, transcription->packTrajectory(guess), ipopt);
  finish(*transcription);
  return s;
}

}  // namespace musco
