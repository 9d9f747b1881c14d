#pragma once
// Everything `musco inverse` can be told (README "musco inverse"; defaults follow MocoInverse).
#include <optional>
#include <string>
#include <vector>

#include "transcription/mesh.hpp"

namespace musco {

/// How measured EMG enters the problem (docs/emg.md): tracked as a cost, or as a hard band.
enum class EmgMode { Track, Bound };

/// `musco inverse --emg …`: EMG envelopes that inform the excitations (inverse/emg_reference.hpp).
struct EmgOptions {
  std::string file;  ///< the EMG table (.sto/.mot); empty: no EMG
  /// "CHANNEL=MUSCLE[+MUSCLE…]" entries (one channel may drive several muscles); empty: every
  /// column of the table names a muscle.
  std::vector<std::string> map;
  EmgMode mode = EmgMode::Track;
  /// Weight W of ∫ Σ (e − s·EMG)² dt; unset: 50 when tracking (Moco's exampleEMGTracking), no
  /// tracking cost in bound mode.
  std::optional<double> weight;
  double band = 0.1;  ///< bound mode: |e − s·EMG| ≤ band (excitation units)
  double scaleLower = 0.01, scaleUpper = 1.0;  ///< bounds of every channel's scale factor s
  double filterHz = 10.0;  ///< zero-phase low-pass of the EMG before resampling; ≤ 0: none
};

/// How tendons are modelled: as the model file says (compliant ones in implicit mode), all
/// rigid, or all compliant in implicit mode.
enum class TendonChoice { Model, Rigid, Implicit };

struct InverseOptions {
  std::string model, kinematics, externalLoads, actuators;
  std::string functionBasedPaths;  ///< a FunctionBasedPathSet file replacing muscle paths
  /// Muscles removed by name, after the function-based paths (the Python API's
  /// Model.remove_muscles; no command-line option).
  std::vector<std::string> removedMuscles;
  std::optional<double> t0, t1;
  double meshInterval = 0.02;
  Scheme scheme = Scheme::HermiteSimpson;
  double filterHz = -1.0;  ///< ≤ 0: off
  bool allowExtraColumns = false;
  std::vector<std::string> weld;
  /// Every muscle removed from the model before reserves are added (Moco's ModOpRemoveMuscles;
  /// `musco track --remove-muscles`).
  bool removeAllMuscles = false;
  TendonChoice tendon = TendonChoice::Model;
  bool ignorePassive = false;
  std::optional<double> activeWidthScale;
  std::optional<double> fiberDamping;
  std::optional<double> reserves;  ///< optimal force of reserve actuators (none if unset)
  std::optional<double> reserveBound;
  /// Reserves on every unconstrained coordinate, also those with a CoordinateActuator (default:
  /// Moco's rule, which skips them).
  bool reservesAllCoordinates = false;
  double reservesWeight = 1.0;
  double minimizeActivations = 0.0;
  double tolerance = 1e-3;
  double constraintTolerance = 1e-3;
  int maxIterations = 3000;
  /// Wall-clock limit on the Ipopt solve, seconds (≤ 0: none; IpoptOptions::maxWallTime).
  double maxTime = 0;
  /// Ipopt's obj_scaling_factor; unset: automatic (nlp/ipopt_solver.hpp).
  std::optional<double> objectiveScaling;
  /// Expert Ipopt options, "NAME=VALUE" each (`--ipopt-option`), set after musco's own.
  std::vector<std::string> ipoptOptions;
  std::string initialGuess =
      "bounds";  ///< "bounds" (midpoint activation 0.5) or "static-optimization"
  bool progress = true;
  EmgOptions emg;
};

}  // namespace musco
