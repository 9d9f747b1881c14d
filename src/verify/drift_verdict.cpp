#include "verify/drift_verdict.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace musco {

DriftVerdict judgeDrift(const ForwardReport& r, double tolerance) {
  DriftVerdict v;
  v.tolerance = tolerance;
  if (!r.reachedEnd())
    v.failures.push_back(
        fmt::format("the forward simulation did not reach the end (t = {:.6g} s): {}",
                    r.reachedTime, r.failure.empty() ? r.stopped : r.failure));
  for (int s = 0; s < static_cast<int>(r.stateNames.size()); ++s) {
    int worst = 0;
    double max = 0;
    for (int k = 0; k < r.drift.rows(); ++k)  // NaN rows: not reached, said above
      if (std::abs(r.drift(k, s)) > max) max = std::abs(r.drift(k, s)), worst = k;
    if (max > tolerance)
      v.failures.push_back(fmt::format(
          "state '{}' drifts from the solution by {:.3g}{} at t = {:.6g} s (tolerance {:g})",
          r.stateNames[s], max, r.isMuscleState(s) ? "" : " " + r.stateUnit(s), r.times[worst],
          tolerance));
  }
  v.pass = v.failures.empty();
  return v;
}

std::string toJson(const DriftVerdict& v, const ForwardReport& r, const std::string& problemFile,
                   const std::string& solutionFile, int indent) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["pass"] = v.pass;
  j["failures"] = v.failures;
  j["problem"] = problemFile;
  j["solution"] = solutionFile;
  j["drift_tolerance"] = v.tolerance;
  j["forward"] = Json::parse(toJson(r));
  return j.dump(indent);
}

}  // namespace musco
