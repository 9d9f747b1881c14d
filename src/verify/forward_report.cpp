// JSON and terminal forms of a ForwardReport (forward_simulation.hpp).
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "verify/forward_simulation.hpp"
#include "verify/statistics_json.hpp"

namespace musco {
namespace {

using Json = nlohmann::ordered_json;

/// {name: value} with NaN as null.
Json named(const std::vector<std::string>& names, const Eigen::VectorXd& v) {
  Json out = Json::object();
  for (int i = 0; i < v.size(); ++i)
    out[names[i]] = std::isfinite(v[i]) ? Json(v[i]) : Json(nullptr);
  return out;
}
Json perCoordinate(const ForwardReport& r, const Eigen::VectorXd& v) {
  return named(r.coordinateNames, v);
}
Json perState(const ForwardReport& r, const Eigen::VectorXd& v) { return named(r.stateNames, v); }

Json forwardJson(const ForwardReport& r);

}  // namespace

std::string toJson(const ForwardReport& r, int indent) { return forwardJson(r).dump(indent); }

std::string addForwardJson(const std::string& verifyJson, const ForwardReport& report, int indent) {
  Json j = Json::parse(verifyJson);
  j["forward"] = forwardJson(report);
  return j.dump(indent);
}

namespace {
Json forwardJson(const ForwardReport& r) {
  Json j;
  j["succeeded"] = r.succeeded();
  j["failure"] = r.failure.empty() ? Json(nullptr) : Json(r.failure);
  j["stopped"] = r.stopped.empty() ? Json(nullptr) : Json(r.stopped);
  j["reached_time"] = r.reachedTime;
  j["balance_residual_max"] =  // null: the producer gave no accelerations to check against
      r.balanceResidualMax.size() > 0 ? perCoordinate(r, r.balanceResidualMax) : Json(nullptr);
  j["drift_end"] = perState(r, r.driftEnd);
  j["drift_at_reached_time"] = perState(r, r.driftLast);
  j["drift_time_exceeding_threshold"] = named(
      r.stateNames, Eigen::Map<const Eigen::VectorXd>(r.driftTimeExceeding.data(),
                                                      Eigen::Index(r.driftTimeExceeding.size())));
  j["drift_rms"] = perState(r, r.driftRms);
  j["drift_max"] = perState(r, r.driftMax);
  j["track_gains"] = r.track ? Json{{"kp", r.trackKp}, {"kd", r.trackKd}} : Json(nullptr);
  if (r.track) {
    j["tracking_force_rms"] = perCoordinate(r, r.trackingForceRms);
    j["tracking_force_max"] = perCoordinate(r, r.trackingForceMax);
  }
  j["statistics"] = internal::statisticsJson(r.statistics);
  j["seconds"] = r.seconds;
  return j;
}
}  // namespace

std::string ForwardReport::stateUnit(int s) const {
  if (isMuscleState(s)) return {};
  return std::string(rotational[stateCoordinates[s]] ? "rad" : "m") + (isSpeed(s) ? "/s" : "");
}

std::string formatSummary(const ForwardReport& r) {
  std::ostringstream out;
  out << fmt::format(
      "forward simulation (CVODES, {} steps, {:.2f} s){}: {}\n", r.statistics.steps, r.seconds,
      r.track ? fmt::format(", tracking KP {} KD {}", r.trackKp, r.trackKd) : "",
      r.reachedEnd()  ? std::string("reached the end")
      : r.succeeded() ? fmt::format("stopped at t = {:.4f} (the model fell)", r.reachedTime)
                      : fmt::format("FAILED at t = {:.4f}", r.reachedTime));
  for (int s = 0; s < static_cast<int>(r.stateNames.size()); ++s) {
    const int e = r.stateCoordinates[s];
    const bool muscle = r.isMuscleState(s);
    const double scale = muscle ? 1.0 : r.rotational[e] ? 180.0 / M_PI : 100.0;
    const std::string unit =
        muscle ? std::string()
               : std::string(r.rotational[e] ? "deg" : "cm") + (r.isSpeed(s) ? "/s" : "");
    out << fmt::format("  {:<22} drift {} {:>9.3f} {} rms {:>8.3f} max {:>8.3f}", r.stateNames[s],
                       r.reachedEnd() ? "at end " : "at stop", r.driftLast[s] * scale, unit,
                       r.driftRms[s] * scale, r.driftMax[s] * scale);
    if (r.stateKinds[s] == ForwardReport::StateKind::Value) {  // the only ones with a threshold
      if (std::isnan(r.driftTimeExceeding[s]))
        out << " | within threshold";
      else
        out << fmt::format(" | exceeds {} at t = {:.3f}", r.rotational[e] ? "1 deg" : "1 cm",
                           r.driftTimeExceeding[s]);
    }
    if (r.track && r.stateKinds[s] == ForwardReport::StateKind::Value)
      out << fmt::format(" | PD force rms {:.3g} max {:.3g}", r.trackingForceRms[e],
                         r.trackingForceMax[e]);
    out << "\n";
  }
  if (r.balanceResidualMax.size() > 0)
    out << fmt::format(
        "  forward model vs force balance at the grid points: max residual {:.2e} "
        "(N·m or N)\n",
        r.balanceResidualMax.maxCoeff());
  if (!r.stopped.empty()) out << "  stopped: " << r.stopped << "\n";
  if (!r.failure.empty()) out << "  failure: " << r.failure << "\n";
  return out.str();
}

}  // namespace musco
