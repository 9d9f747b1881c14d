// JSON and terminal forms of a VerifyReport (verify_report.hpp).
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "verify/statistics_json.hpp"
#include "verify/verify_report.hpp"

namespace musco {
namespace {

using Json = nlohmann::ordered_json;

Json errorsJson(const ReplayErrors& e) {
  return Json{{"activation_rms", e.activationRms},
              {"activation_max", e.activationMax},
              {"tendon_force_rms", e.tendonForceRms},
              {"tendon_force_max", e.tendonForceMax}};
}

Json comparisonJson(const VerifyReport& r, const ReplayComparison& c) {
  Json muscles = Json::object();
  for (size_t m = 0; m < c.muscles.size(); ++m)
    muscles[r.muscleNames[m]] = errorsJson(c.muscles[m]);
  return Json{{"overall", errorsJson(c.overall)}, {"muscles", muscles}};
}

Json replayStatisticsJson(const VerifyReport& r, const MuscleReplay& replay) {
  Json muscles = Json::object();
  for (size_t m = 0; m < replay.statistics.size(); ++m)
    muscles[r.muscleNames[m]] = internal::statisticsJson(replay.statistics[m]);
  return Json{{"total", internal::statisticsJson(replay.total)}, {"muscles", muscles}};
}

Json perCoordinate(const VerifyReport& r, const Eigen::VectorXd& v) {
  Json out = Json::object();
  for (int e = 0; e < v.size(); ++e) out[r.coordinateNames[e]] = v[e];
  return out;
}

Json replayJson(const VerifyReport& r, const MuscleReplay& replay, const ReplayComparison& c) {
  Json j = comparisonJson(r, c);
  Json failures = Json::array();
  for (const std::string& f : replay.failures)
    if (!f.empty()) failures.push_back(f);
  j["failures"] = failures;
  if (replay.integrator == ReplayIntegrator::Idas)
    j["initial_residual"] = replay.worstInitialResidual;
  return j;
}

}  // namespace

std::string toJson(const VerifyReport& r, int indent) {
  const VerifyThresholds& t = r.thresholds;
  Json j;
  j["pass"] = r.pass;
  j["failures"] = r.failures;
  j["scheme"] = toString(r.scheme);
  j["num_grid_points"] = r.times.size();
  j["initial_time"] = r.times.empty() ? 0.0 : r.times.front();
  j["final_time"] = r.times.empty() ? 0.0 : r.times.back();
  j["thresholds"] = Json{{"activation_rms", t.activationRms},
                         {"tendon_force_rms", t.tendonForceRms},
                         {"activation_max", t.activationMax},
                         {"tendon_force_max", t.tendonForceMax},
                         {"cvodes_idas_difference", t.integratorDifference},
                         {"joint_moment_relative", t.jointMomentRelative},
                         {"joint_moment_absolute", t.jointMomentAbsolute}};
  if (r.ranCvodes) j["cvodes"] = replayJson(r, r.cvodes, r.cvodesErrors);
  if (r.ranIdas) j["idas"] = replayJson(r, r.idas, r.idasErrors);
  if (r.ranCvodes && r.ranIdas)
    j["cvodes_idas_difference"] = comparisonJson(r, r.cvodesIdasDifference);
  Json moments;
  moments["net_rms"] = perCoordinate(r, r.netForceRms);
  moments["muscle_moment_scale"] = perCoordinate(r, r.muscleMomentScale);
  moments["solution"] = perCoordinate(r, r.solutionJointMomentRms);
  if (r.ranCvodes) moments["cvodes"] = perCoordinate(r, r.cvodesJointMomentRms);
  if (r.ranIdas) moments["idas"] = perCoordinate(r, r.idasJointMomentRms);
  j["joint_moment_rms"] = moments;
  Json statistics = Json::object();
  if (r.ranCvodes) statistics["cvodes"] = replayStatisticsJson(r, r.cvodes);
  if (r.ranIdas) statistics["idas"] = replayStatisticsJson(r, r.idas);
  j["statistics"] = statistics;
  return j.dump(indent);
}

std::string formatSummary(const VerifyReport& r) {
  std::ostringstream out;
  out << fmt::format("verify ({}, {} grid points): {}\n", toString(r.scheme), r.times.size(),
                     r.pass ? "PASS" : "FAIL");
  auto line = [&](const char* name, const ReplayErrors& e, const IntegratorStatistics* s) {
    out << fmt::format(
        "  {:<8} activation rms {:.2e} max {:.2e} | tendon force rms {:.2e} max {:.2e}", name,
        e.activationRms, e.activationMax, e.tendonForceRms, e.tendonForceMax);
    if (s) out << fmt::format(" | {} steps", s->steps);
    out << "\n";
  };
  if (r.ranCvodes) line("cvodes", r.cvodesErrors.overall, &r.cvodes.total);
  if (r.ranIdas) line("idas", r.idasErrors.overall, &r.idas.total);
  if (r.ranCvodes && r.ranIdas) line("cvodes-idas", r.cvodesIdasDifference.overall, nullptr);
  for (const std::string& f : r.failures) out << "  " << f << "\n";
  return out.str();
}

}  // namespace musco
