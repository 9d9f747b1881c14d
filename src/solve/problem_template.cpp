#include "solve/problem_template.hpp"

#include <fmt/format.h>

#include "solve/problem_file.hpp"

namespace musco {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

const char* boolean(bool b) { return b ? "true" : "false"; }

}  // namespace

std::string problemFileTemplate(const std::string& modelFile) {
  const ProblemFile d;  // the reader's defaults
  const TranscriptionOptions& tr = d.transcription;
  std::string t = fmt::format(
      "# musco solve problem file, written by `musco solve --write-setup` (musco {}).\n"
      "# Run: musco solve THIS.toml [--output SOL.sto]. Every key with its default; the tables\n"
      "# a problem names itself are commented-out examples. Reference: docs/solve.md.\n"
      "# Paths are relative to this file.\n",
      MUSCO_VERSION);
  t += fmt::format(
      "\n[model]\n"
      "# The OpenSim model (.osim) (required)\n"
      "file = {}\n"
      "# An OpenSim ForceSet .xml of extra actuators (names the model has are kept from it)\n"
      "# actuators = \"actuators.xml\"\n"
      "# Joints replaced by welds at the default pose (a name or an array of names)\n"
      "weld = []\n"
      "# Optimal force of one reserve CoordinateActuator per unconstrained coordinate without one\n"
      "# reserves = 1\n"
      "# Reserve controls in [-B, B] (needs reserves; default unbounded)\n"
      "# reserve-bound = 1\n"
      "# Remove every muscle (Moco's ModOpRemoveMuscles)\n"
      "remove-muscles = {}\n"
      "# Muscle tendons: \"model\" (each muscle's ignore_tendon_compliance), \"rigid\", "
      "\"compliant\"\n"
      "tendon = {}\n"
      "# Turn the muscles' passive fiber force off (ModOpIgnorePassiveFiberForcesDGF)\n"
      "ignore-passive = {}\n",
      quoted(modelFile), boolean(d.removeMuscles), quoted(d.tendon), boolean(d.ignorePassive));
  t += fmt::format(
      "\n[dynamics]\n"
      "# \"explicit\" (u' from the mass matrix) or \"implicit\" (accelerations as variables)\n"
      "mode = {}\n",
      quoted(d.dynamicsMode));
  t += fmt::format(
      "\n[transcription]\n"
      "# \"hermite-simpson\" or \"trapezoidal\"\n"
      "scheme = {}\n"
      "# Mesh interval in s (N = ceil(window / H)); or num-intervals = N instead\n"
      "mesh-interval = {}\n"
      "# num-intervals = 50\n",
      quoted(toString(tr.scheme)), tr.meshInterval);
  t += fmt::format(
      "\n[time]\n"
      "# Initial time (s)\n"
      "initial = {}\n"
      "# Final time (s); final = [lo, hi] frees it, with final-guess = TG [the midpoint]\n"
      "final = {}\n"
      "# final-guess = 1\n",
      d.initialTime, d.finalTime);
  t += "\n# Bounds per variable path: a number fixes, [lo, hi] bounds (inf allowed). Defaults:\n"
       "# coordinate ranges, speeds in [-50, 50], controls in [min_control, max_control].\n"
       "[bounds]\n"
       "# \"/jointset/<joint>/<coord>/value\" = { bounds = [-1, 1], initial = 0, final = 0.5 }\n"
       "# \"/forceset/<actuator>\" = [-1, 1]\n"
       "\n# Goals, one table each, objective_<name> in the solution. Types: control-effort,\n"
       "# final-time, state-tracking, periodicity, average-speed, sum-squared-states,\n"
       "# implicit-accelerations, multiplier-penalty (their keys: docs/solve.md).\n"
       "# [goals.effort]\n"
       "# type = \"control-effort\"\n"
       "# weight = 1\n"
       "\n# Time-invariant parameters (a body's mass), with bounds and a guess\n"
       "[parameters]\n"
       "# \"/bodyset/<body>/mass\" = { bounds = [0.5, 5], guess = 2 }\n"
       "\n# Holonomic constraints with multipliers (implicit mode)\n"
       "# [constraints.tip]\n"
       "# type = \"point-on-line\"\n"
       "# body = \"<body>\"\n"
       "# station = [0, 0, 0]\n"
       "# point = [0, 0, 0]\n"
       "# normals = [0, 1, 0]\n"
       "\n# Linear path constraints lo <= sum of c * variable <= hi at the mesh points\n"
       "# [path-constraints.limit]\n"
       "# type = \"linear\"\n"
       "# terms = { \"/jointset/<joint>/<coord>/speed\" = 1 }\n"
       "# bounds = [-inf, 1]\n"
       "# at-midpoints = false\n"
       "\n[initial-guess]\n"
       "# A previous solution (.sto) to start from; default: the bounds' midpoints\n"
       "# file = \"previous.sto\"\n";
  t += fmt::format(
      "\n[solver]\n"
      "# Ipopt's tol, dual and complementarity tolerances (objective scaled automatically)\n"
      "tolerance = {}\n"
      "# Ipopt's constr_viol_tol\n"
      "constraint-tolerance = {}\n"
      "# Ipopt's max_iter\n"
      "max-iterations = {}\n"
      "# Wall-clock limit on the solve in s (default none)\n"
      "# max-time = 60\n"
      "# \"limited-memory\", \"exact\" or \"exact-analytic\"\n"
      "hessian = {}\n"
      "# Threads evaluating the grid points (0: the hardware threads, at most 8)\n"
      "threads = {}\n"
      "# Ipopt options set after musco's own, NAME=VALUE (for experts and benchmarks)\n"
      "# ipopt-option = [\"mu_init=0.01\"]\n",
      d.tolerance, d.constraintTolerance, d.maxIterations, quoted(d.hessian), tr.threads);
  t += "\n[output]\n"
       "# The solution table (.sto); --output overrides it\n"
       "# solution = \"solution.sto\"\n";
  return t;
}

}  // namespace musco
