#pragma once
// The model of a `musco solve` problem: the .osim read and edited as the problem file says
// (actuators file, welds, reserves, muscles removed), checked for what the explicit multibody
// dynamics supports, with the names of its variables:
//   states   /jointset/<joint>/<coord>/value, /jointset/<joint>/<coord>/speed, per independent
//            coordinate (unlocked, not a coupler dependent), interleaved as Moco orders them;
//   controls /forceset/<actuator>, per enabled CoordinateActuator (reserves included).
// Refused with an InputError naming the model and the component: enabled muscles (unless
// model.remove-muscles), Point/Torque actuators, CoordinateLimitForces, prescribed coordinates
// and Ball/Free joints on an independent coordinate (the dynamics cannot apply them yet).
#include <memory>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "solve/problem_file.hpp"

namespace musco {

class SimbodyModel;

struct SolveModel {
  SolveModel();
  ~SolveModel();
  ModelSpec spec;  ///< after the edits
  std::unique_ptr<SimbodyModel> model;
  std::vector<int> coordinates;  ///< ModelSpec indices of the independent coordinates
  std::vector<int> actuators;    ///< ModelSpec indices of the controls' actuators
  std::vector<std::string> stateNames, controlNames;
  std::vector<std::string> notes;  ///< what the edits did, for the summary
};

std::unique_ptr<SolveModel> loadSolveModel(const ProblemFile& problem);

/// "/jointset/<joint>/<coordinate>" of ModelSpec coordinate `c`.
std::string coordinatePath(const ModelSpec& spec, int c);

}  // namespace musco
