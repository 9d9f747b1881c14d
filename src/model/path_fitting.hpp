#pragma once
// Fits a FunctionBasedPath (a MultivariatePolynomialFunction of the coordinates,
// model/function_based_path.hpp) to each muscle's GeometryPath around a motion, as Moco's
// PolynomialPathFitter does (OpenSim 4.5): a file OpenSim reads with
// ModOpReplacePathsWithFunctionBasedPaths (io/function_based_paths.hpp writes it).
//
//   coordinates   those a muscle's unit-tension moment arm reaches momentArmThreshold on over
//                 the frames, as PolynomialPathFitter chooses them
//                 (couplers' dependents and locked coordinates excluded), in model order
//   samples       per frame q_f, samplesPerFrame points of a Latin hypercube in
//                 q_f ± b (b = boundsDegrees for rotations, boundsMetres for translations,
//                 clamped to the coordinates' ranges; dependents follow their couplers)
//   fit           min_c Σ_s (P_c(x_s) − l_s)² + Σ_s Σ_k (−∂P_c/∂x_k(x_s) − r_sk)²: lengths and
//                 moment arms together, equally weighted (as PolynomialPathFitter), linear least
//                 squares (Householder QR) on the training samples; order fixed, or the lowest
//                 of minOrder…maxOrder whose training RMS errors are both within tolerance
//                 (else maxOrder)
//   r_sk          by default the length's own derivative r = −dL/dq (LengthDerivative, exact),
//                 the only moment arm a function P can have (r = −∂P/∂q). PolynomialPathFitter
//                 fits OpenSim's unit-tension computeMomentArm instead (momentArms =
//                 UnitTension), which on two-wrap paths is not the derivative of the length it
//                 reports (stale tangent points, model/path_geometry.hpp): rajagopal80's
//                 gastrocnemius lateralis differs from −dL/dq by ~7 mm RMS, and a fit of both
//                 misses the lengths by 2 mm RMS (tests/model/path_fitting_test.cpp)
//   held out      every heldOutEvery-th sample is never fitted: its errors, and those on the
//                 motion's own frames, are reported
// Deterministic: the samples come from a fixed generator seeded by `seed`.
#include <cstdint>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"

namespace musco {

struct PathFitOptions {
  int order = 0;  ///< > 0: this order; 0: the lowest of minOrder…maxOrder within tolerance
  int minOrder = 2, maxOrder = 6;
  double lengthTolerance = 1e-4;     ///< training RMS, m
  double momentArmTolerance = 1e-4;  ///< training RMS, m
  double momentArmThreshold = 1e-3;  ///< m
  double boundsDegrees = 10.0;
  double boundsMetres = 0.01;
  int samplesPerFrame = 25;
  int heldOutEvery = 5;
  std::uint64_t seed = 1;
  /// The moment arms fitted: −dL/dq (consistent with the lengths) or OpenSim's unit-tension ones.
  MomentArmDefinition momentArms = MomentArmDefinition::LengthDerivative;
};

/// Errors of one fitted path, m (RMS and largest absolute): moment arms against the fitted
/// definition, and against OpenSim's unit-tension moment arms (equal when those were fitted).
struct PathFitErrors {
  double lengthRms = 0, lengthMax = 0, momentArmRms = 0, momentArmMax = 0;
  double openSimMomentArmRms = 0, openSimMomentArmMax = 0;
};

struct FittedPath {
  int muscle = -1;  ///< index into ModelSpec::muscles
  FunctionBasedPathSpec path;
  PathFitErrors training, heldOut, motion;
};

struct PathFitResult {
  std::vector<FittedPath> paths;
  std::vector<std::string> crossingNothing;  ///< muscles below the threshold everywhere
  int frames = 0, trainingSamples = 0, heldOutSamples = 0;
};

/// Fits every muscle of `spec` (all with GeometryPaths, else InputError) around the states of
/// `kinematics` at `frameTimes`; `motionTimes` are the frames the `motion` errors are taken at.
PathFitResult fitFunctionBasedPaths(const ModelSpec& spec, const PrescribedKinematics& kinematics,
                                    const std::vector<double>& frameTimes,
                                    const std::vector<double>& motionTimes,
                                    const PathFitOptions& options);

}  // namespace musco
