#pragma once
// The ForwardProblem (forward_problem.hpp) of a full-dynamics solution in Moco's trajectory
// layout (`musco solve` and `musco track` write it): the model's independent coordinates
// integrated from the solution's first row, driven by its /forceset/<actuator> controls
// interpolated as the transcription implies; the reference is the solution's own
// /jointset/<joint>/<coord>/value and /speed states (exact at the grid times; between them q
// is the Hermite interpolant of value and speed, u the control interpolant), so the drift of
// every state is measured against the solution's trajectory. Locked coordinates hold their
// default values.
// Muscles (DeGrooteFregly2016, as the solve converts them): /forceset/<m> drives each by its
// excitation; /forceset/<m>/activation (with activation dynamics) and
// /forceset/<m>/normalized_tendon_force (compliant tendons, integrated here with the explicit
// tendon dynamics as the inverse verification does) are the initial muscle states from the
// first row and are compared with the solution at every grid time.
#include <string>
#include <vector>

#include "muscle/degroote_fregly_muscle.hpp"
#include "transcription/mesh.hpp"
#include "verify/forward_problem.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct Table;

/// What the forward problem needs of the solved model (everything must outlive the problem).
struct SolutionModel {
  const ModelSpec* spec = nullptr;
  const SimbodyModel* model = nullptr;
  const AppliedLoads* loads = nullptr;       ///< null: none
  std::vector<int> coordinates;              ///< ModelSpec indices of the independent coordinates
  std::vector<int> actuators;                ///< ModelSpec indices of the controls' actuators
  std::vector<std::string> controlNames;     ///< per actuator: its column (/forceset/<name>)
  const MuscleGeometry* geometry = nullptr;  ///< required with muscles
  const std::vector<DeGrooteFregly2016Muscle>* muscles = nullptr;  ///< null: none
  std::vector<int> muscleIndices;  ///< per muscle: its ModelSpec index
};

/// Fills `problem` from the solution table `t` (read from `solutionFile`) on the grid of
/// `scheme`. Throws InputError naming the file and column: a state or control of the model
/// missing, a non-finite value, or times that are no grid of `scheme`.
MUSCO_VERIFY_API void fillSolutionForwardProblem(const SolutionModel& model, const Table& t,
                                                 const std::string& solutionFile, Scheme scheme,
                                                 ForwardProblem& problem);

}  // namespace musco
