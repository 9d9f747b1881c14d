#pragma once
// OpenSim 4.5 FunctionBasedPaths (Simulation/Model/FunctionBasedPath) → ModelSpec.
//
//   <FunctionBasedPath name="…">
//     <coordinate_paths>/jointset/hip_r/hip_flexion_r /jointset/hip_r/hip_adduction_r …
//     <length_function><MultivariatePolynomialFunction>
//        <coefficients>c_0 … c_{N−1}</coefficients> <dimension>d</dimension> <order>p</order>
//
// read in two places: inside a muscle in place of its GeometryPath (`name="path"`, io/osim_muscles)
// and from a `Set_FunctionBasedPath_` file whose objects are named by the force's path
// ("/forceset/addbrev_r"), applied here as Moco's ModOpReplacePathsWithFunctionBasedPaths:
// each named muscle's path is replaced, the others keep theirs. The coefficient order is
// OpenSim's (signal/multivariate_polynomial.hpp). Every function must be a
// MultivariatePolynomialFunction: length_function (dimension d = the coordinate count),
// optionally moment_arm_functions (d of them, dimension d) and lengthening_speed_function
// (dimension 2d: values then speeds), which OpenSim then uses instead of the derivatives of
// length_function (model/function_based_path.hpp).
//
// Errors (InputError naming file, line and element): an unknown muscle or coordinate, a
// coordinate path naming the wrong joint, coordinate_paths not matching the dimension, a
// coefficient count other than C(d + p, p), another function type, moment arm functions not one
// per coordinate, a function of the wrong dimension.
#include <optional>
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

/// One <FunctionBasedPath> as written, before any model resolves it (`musco info`).
struct FunctionBasedPathEntry {
  std::string force;                         ///< the name attribute ("/forceset/addbrev_r")
  std::vector<std::string> coordinatePaths;  ///< one per dimension
  MultivariatePolynomialSpec polynomial;     ///< checked: C(d + p, p) coefficients
  std::vector<MultivariatePolynomialSpec> momentArms;          ///< empty or d, dimension d
  std::optional<MultivariatePolynomialSpec> lengtheningSpeed;  ///< dimension 2d
  std::string origin;                                          ///< "file:line"
};

/// The paths of a FunctionBasedPathSet file, checked as far as no model is needed.
std::vector<FunctionBasedPathEntry> readFunctionBasedPathSet(const std::string& file);

/// Replaces the paths of the muscles `file` names; returns how many were replaced.
int applyFunctionBasedPathSet(const std::string& file, ModelSpec& spec);
/// The same from a string; `file` names the source in messages.
int applyFunctionBasedPathSetString(const std::string& xml, const std::string& file,
                                    ModelSpec& spec);

/// The FunctionBasedPathSet file (OpenSim 4.5's `Set_FunctionBasedPath_`, document version
/// 40600) of the muscles of `spec` whose functionBasedPath is set, with coordinate paths
/// /jointset/<joint>/<coordinate> and full-precision coefficients. Welded (frozen) arguments
/// have no coordinate to name: an Error.
std::string formatFunctionBasedPathSet(const ModelSpec& spec);

}  // namespace musco
