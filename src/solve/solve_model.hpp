#pragma once
// The model of a `musco solve` problem: the .osim read and edited as the problem file says
// (actuators file, welds, reserves, muscles removed), checked for what the explicit multibody
// dynamics supports, with the names of its variables:
//   states   /jointset/<joint>/<coord>/value, /jointset/<joint>/<coord>/speed, per independent
//            coordinate (unlocked, not a coupler dependent), interleaved as Moco orders them;
//            then /forceset/<muscle>/activation per muscle with activation dynamics and
//            /forceset/<muscle>/normalized_tendon_force per compliant tendon (Moco's names);
//   controls /forceset/<actuator>, per enabled CoordinateActuator (reserves included), then
//            /forceset/<muscle> (the excitation) per enabled muscle;
//   algebraic /forceset/<muscle>/implicitderiv_normalized_tendon_force per compliant tendon.
// Muscles of any OpenSim type become DeGrooteFregly2016 muscles (muscle/muscle_conversion.hpp,
// as Moco's ModOpReplaceMusclesWithDeGrooteFregly2016), compliant tendons in implicit mode.
// Refused with an InputError naming the model and the component: Point/Torque actuators,
// CoordinateLimitForces, prescribed coordinates and Ball/Free joints on an independent
// coordinate (the dynamics cannot apply them yet).
#include <memory>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "solve/problem_file.hpp"

namespace musco {

class SimbodyModel;
class MuscleGeometry;

struct SolveModel {
  SolveModel();
  ~SolveModel();
  ModelSpec spec;  ///< after the edits
  std::unique_ptr<SimbodyModel> model;
  std::vector<int> coordinates;    ///< ModelSpec indices of the independent coordinates
  std::vector<int> actuators;      ///< ModelSpec indices of the controls' actuators
  std::vector<int> muscleIndices;  ///< ModelSpec indices of the enabled muscles
  std::vector<DeGrooteFregly2016Muscle> muscles;  ///< per muscleIndices
  std::unique_ptr<MuscleGeometry> geometry;       ///< null without muscles
  std::vector<std::string> stateNames, controlNames, algebraicNames;
  std::vector<std::string> notes;  ///< what the edits did, for the summary
};

std::unique_ptr<SolveModel> loadSolveModel(const ProblemFile& problem);

}  // namespace musco
