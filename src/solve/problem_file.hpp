#pragma once
// The problem file of `musco solve` (TOML; the reference is docs/solve.md): a general optimal
// control problem on an OpenSim model whose coordinate values and speeds are states and whose
// CoordinateActuators are controls. readProblemFile checks every key and value and resolves
// relative paths against the file's folder; nothing is loaded here (the model and tables are
// read by prepareSolve, solve/solve_case.hpp). Every InputError names the file, the line and
// the key (`time.final`, `bounds."/forceset/tau"`).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ocp/variable.hpp"
#include "transcription/mesh.hpp"

namespace musco {

/// Where a key sits, for messages that name it.
struct KeyLocation {
  std::string key;  ///< dotted path, e.g. bounds."/jointset/pin/theta/value".final
  int line = 0;
};

/// [bounds] "<path>" = { bounds, initial, final }: a number fixes, [lo, hi] bounds.
struct VariableBoundsEntry {
  std::string path;  ///< /jointset/<joint>/<coord>/value|speed or /forceset/<actuator>
  KeyLocation where;
  std::optional<Bounds> bounds, initial, final;
};

enum class GoalType {
  ControlEffort,
  FinalTime,
  StateTracking,
  Periodicity,
  AverageSpeed,
  SumSquaredStates,
  ImplicitAccelerations,
  MultiplierPenalty
};

/// periodicity: x_final(final) = ± x_initial(initial) (Moco's MocoPeriodicityGoalPair).
struct PeriodicityEntry {
  std::string initial, final;  ///< variable paths (states or controls)
  bool negate = false;
  KeyLocation where;
};
enum class GoalMode { Cost, EndpointConstraint };

struct GoalEntry {
  std::string name;  ///< the table's name under [goals]: objective_<name> in the solution
  KeyLocation where;
  GoalType type = GoalType::ControlEffort;
  GoalMode mode = GoalMode::Cost;
  double weight = 1.0;
  /// Per control (effort) or per reference column (tracking); others default to 1.
  std::vector<std::pair<std::string, double>> weights;
  KeyLocation weightsWhere;
  std::string reference;            ///< state tracking: the table file
  bool allowUnusedColumns = false;  ///< state tracking: ignore columns that are no state
  /// Endpoint-constraint form of final-time: t_f − t_0 ∈ bounds.
  std::optional<Bounds> bounds;
  std::vector<PeriodicityEntry> pairs;  ///< periodicity
  std::string coordinate;               ///< average-speed: /jointset/<joint>/<coord>
  double speed = 0;                     ///< average-speed: v (m/s or rad/s)
};

/// [parameters] "<path>" = { bounds = [lo, hi], guess = g }: a time-invariant variable.
struct ParameterEntry {
  std::string path;  ///< /bodyset/<body>/mass
  KeyLocation where;
  Bounds bounds;
  std::optional<double> guess;  ///< default: the bounds' midpoint
};

/// [constraints.<name>] type = "point-on-line": station `station` of body `body` held on the
/// line through `point` whose unit normals are `normals` (one for a planar model, two in 3D).
struct ConstraintEntry {
  std::string name;
  KeyLocation where;
  std::string body;
  std::array<double, 3> station{0, 0, 0}, point{0, 0, 0};
  std::vector<std::array<double, 3>> normals;
};

/// [path-constraints.<name>] type = "linear": lo ≤ Σ_j c_j z_j ≤ hi at every mesh point (and at
/// Hermite–Simpson midpoints when `atMidpoints`).
struct PathConstraintEntry {
  std::string name;
  KeyLocation where, termsWhere;
  std::vector<std::pair<std::string, double>> terms;  ///< variable path, coefficient
  Bounds bounds;
  bool atMidpoints = false;
};

struct ProblemFile {
  std::string file;  ///< the problem file itself
  // [model]
  std::string model;
  std::vector<std::string> weld;
  std::string actuators;
  std::optional<double> reserves, reserveBound;
  bool removeMuscles = false;
  /// Muscles (as DeGrooteFregly2016): "model" (each muscle's ignore_tendon_compliance),
  /// "rigid" or "compliant" (implicit tendon dynamics); passive fiber force off if set.
  std::string tendon = "model";
  bool ignorePassive = false;
  // [dynamics]
  std::string dynamicsMode = "explicit";
  // [transcription]
  TranscriptionOptions transcription;
  // [time]
  double initialTime = 0, finalTime = 1;  ///< with a free final time, finalTime is the guess
  std::optional<Bounds> finalTimeBounds;  ///< set: t_f free within these
  // [bounds]
  std::vector<VariableBoundsEntry> bounds;
  // [goals.<name>]
  std::vector<GoalEntry> goals;
  // [parameters]
  std::vector<ParameterEntry> parameters;
  // [constraints.<name>]
  std::vector<ConstraintEntry> constraints;
  // [path-constraints.<name>]
  std::vector<PathConstraintEntry> pathConstraints;
  // [initial-guess]
  std::string guessFile;  ///< empty: from the bounds
  // [solver]
  double tolerance = 1e-4, constraintTolerance = 1e-4;
  int maxIterations = 3000;
  double maxTime = 0;  ///< [solver] max-time: wall-clock limit on the solve, s (0: none)
  /// "limited-memory", "exact" (Simbody's terms by second differences) or "exact-analytic"
  /// (Ipopt's exact mode without them: DifferencedCurvature::Omitted).
  std::string hessian = "limited-memory";
  /// [solver] ipopt-option: NAME, VALUE pairs set after musco's own Ipopt settings (each checked
  /// against Ipopt's registry when the file is read); `musco solve --ipopt-option` appends.
  std::vector<std::pair<std::string, std::string>> ipoptOptions;
  // [output]
  std::string output;
};

/// Throws InputError (file, line, key) on malformed TOML, an unknown key, a value of the wrong
/// type or out of range, or a missing required key (model.file).
ProblemFile readProblemFile(const std::string& path);

}  // namespace musco
