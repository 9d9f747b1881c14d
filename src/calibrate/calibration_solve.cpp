#include "calibrate/calibration_solve.hpp"

#include <chrono>

#include "common/error.hpp"
#include "transcription/transcription.hpp"

namespace musco {

CalibrationSolution solveCalibration(const CalibrationProblem& problem,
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
  s.result = solveWithIpopt(*transcription,
                            transcription->packTrajectory(problem.calcInitialGuess()), ipopt);
  s.trajectory = transcription->unpackTrajectory(s.result.x.data());
  s.estimates = problem.extractParameters(s.trajectory);
  s.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace musco
