#include "calibrate/calibration_solve.hpp"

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
  s.transcription = createTranscription(problem.getOcp(), options);
  const Transcription* transcription = s.transcription.get();
  IpoptOptions ipopt = ipoptOptionsOf(first.options);
  ipopt.onIteration = onIteration;
  Eigen::MatrixXd guess = problem.calcInitialGuess();
  if (fixedParameters) {
    MUSCO_ASSERT(fixedParameters->getOcp().numPointVariables() ==
                 problem.getOcp().numPointVariables());
    const std::unique_ptr<Transcription> fixed =
        createTranscription(fixedParameters->getOcp(), options);
    const SolveResult first = solveWithIpopt(*fixed, fixed->packTrajectory(guess), ipopt);
    s.phaseOneIterations = first.iterations;
    if (!first.success) {  // the trials' own problems fail: report that solve
      s.result = first;
      s.trajectory = fixed->unpackTrajectory(first.x.data());
      s.estimates = problem.extractParameters(s.trajectory);
      s.transcription = createTranscription(fixedParameters->getOcp(), options);
      s.solveSeconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return s;
    }
    guess = fixed->unpackTrajectory(first.x.data());
  }
  s.result = solveWithIpopt(*transcription, transcription->packTrajectory(guess), ipopt);
  s.trajectory = transcription->unpackTrajectory(s.result.x.data());
  s.estimates = problem.extractParameters(s.trajectory);
  s.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace musco
