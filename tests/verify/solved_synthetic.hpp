#pragma once
// The synthetic one-hinge muscle redundancy problem of tests/inverse, solved tightly, for the
// replay tests.
#include <memory>

#include "../inverse/synthetic_problem.hpp"
#include "common/error.hpp"
#include "nlp/ipopt_solver.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {

struct SolvedSynthetic {
  std::unique_ptr<MuscleRedundancyProblem> problem;
  TranscriptionOptions options;
  Eigen::MatrixXd trajectory;
  int iterations = 0;
};

inline TranscriptionOptions meshOptions(Scheme scheme, int intervals) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.numIntervals = intervals;
  return o;
}

/// `c` must be built on the grid of `options`.
inline SolvedSynthetic solveCase(SyntheticCase c, const TranscriptionOptions& options) {
  SolvedSynthetic s;
  s.options = options;
  s.problem = std::make_unique<MuscleRedundancyProblem>(c.muscles, c.actuators, c.data);
  auto transcription = createTranscription(s.problem->getOcp(), options);
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-9;
  ipopt.constraintTolerance = 1e-11;
  ipopt.progress = false;
  const SolveResult result = solveWithIpopt(
      *transcription, transcription->packTrajectory(s.problem->calcInitialGuess()), ipopt);
  if (!result.success) throw Error("synthetic solve failed: " + result.statusText);
  s.iterations = result.iterations;
  s.trajectory = transcription->unpackTrajectory(result.x.data());
  return s;
}

inline SolvedSynthetic solveSynthetic(const TranscriptionOptions& options) {
  return solveCase(syntheticCase(options), options);
}

}  // namespace musco::testing
