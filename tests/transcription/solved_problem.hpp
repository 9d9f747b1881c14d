#pragma once
// A problem transcribed and solved by Ipopt, for the tests that solve known-answer problems
// (tests/transcription, tests/dynamics).
#include <Eigen/Core>
#include <memory>

#include "nlp/ipopt_solver.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {

struct Solved {
  std::unique_ptr<Transcription> transcription;
  SolveResult result;
  Eigen::MatrixXd Z;  // G × n_z
};

/// Tolerances 1e-10 unless `ipopt` says otherwise; no progress output. `guess`: a trajectory
/// (G × n_z), or the problem's VariableInfo guesses.
inline Solved solveProblem(
    const OcpProblem& problem, const TranscriptionOptions& options,
    IpoptOptions ipopt =
        [] {
          IpoptOptions o;
          o.tolerance = 1e-10;
          o.constraintTolerance = 1e-10;
          return o;
        }(),
    const Eigen::MatrixXd* guess = nullptr) {
  Solved s;
  s.transcription = createTranscription(problem, options);
  ipopt.progress = false;
  const Eigen::VectorXd x0 =
      guess ? s.transcription->packTrajectory(*guess) : s.transcription->initialGuess();
  s.result = solveWithIpopt(*s.transcription, x0, ipopt);
  s.Z = s.transcription->unpackTrajectory(s.result.x.data());
  return s;
}

}  // namespace musco::testing
