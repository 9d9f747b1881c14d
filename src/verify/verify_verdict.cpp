// The verdict of verify_report.hpp: one sentence per failed check, naming the worst muscle.
#include <fmt/format.h>

#include <cmath>

#include "verify/verify_report.hpp"

namespace musco {
namespace {

struct Metric {
  const char* name;
  double ReplayErrors::*value;
  double VerifyThresholds::*threshold;
};

constexpr Metric kMetrics[] = {
    {"activation_rms", &ReplayErrors::activationRms, &VerifyThresholds::activationRms},
    {"tendon_force_rms", &ReplayErrors::tendonForceRms, &VerifyThresholds::tendonForceRms},
    {"activation_max", &ReplayErrors::activationMax, &VerifyThresholds::activationMax},
    {"tendon_force_max", &ReplayErrors::tendonForceMax, &VerifyThresholds::tendonForceMax},
};

bool within(double value, double limit) { return value <= limit; }  // NaN fails

// The muscle with the largest value (a NaN, from a failed replay, counts as the largest).
int worstMuscle(const ReplayComparison& c, double ReplayErrors::*value) {
  int worst = -1;
  for (int m = 0; m < static_cast<int>(c.muscles.size()); ++m) {
    const double v = c.muscles[m].*value;
    if (worst < 0) {
      worst = m;
      continue;
    }
    const double w = c.muscles[worst].*value;
    if (std::isnan(w)) continue;
    if (std::isnan(v) || v > w) worst = m;
  }
  return worst;
}

void checkReplay(const VerifyReport& r, const char* integrator, const MuscleReplay& replay,
                 const ReplayComparison& errors, const Eigen::VectorXd& jointMoments,
                 std::vector<std::string>& failures) {
  for (const std::string& f : replay.failures)
    if (!f.empty()) failures.push_back(fmt::format("{}: integration failed: {}", integrator, f));
  for (const Metric& metric : kMetrics) {
    const double value = errors.overall.*metric.value, limit = r.thresholds.*metric.threshold;
    if (within(value, limit)) continue;
    const int worst = worstMuscle(errors, metric.value);
    int above = 0;
    for (const ReplayErrors& e : errors.muscles) above += !within(e.*metric.value, limit);
    failures.push_back(fmt::format(
        "{}: {} {:.3g} exceeds {:.3g}; worst muscle '{}' ({:.3g}), {} of {} muscles above",
        integrator, metric.name, value, limit, worst >= 0 ? r.muscleNames[worst] : "?",
        worst >= 0 ? errors.muscles[worst].*metric.value : value, above, errors.muscles.size()));
  }
  for (int e = 0; e < jointMoments.size(); ++e) {
    const double limit = r.thresholds.jointMomentRelative * r.netForceRms[e] +
                         r.thresholds.tendonForceRms * r.muscleMomentScale[e] +
                         r.thresholds.jointMomentAbsolute;
    if (within(jointMoments[e], limit)) continue;
    failures.push_back(
        fmt::format("{}: joint moment RMS error {:.3g} at coordinate '{}' exceeds {:.3g} "
                    "(= {:g} × net RMS {:.3g} + {:g} × muscle moment scale {:.3g} + {:g})",
                    integrator, jointMoments[e], r.coordinateNames[e], limit,
                    r.thresholds.jointMomentRelative, r.netForceRms[e], r.thresholds.tendonForceRms,
                    r.muscleMomentScale[e], r.thresholds.jointMomentAbsolute));
  }
}

}  // namespace

void evaluateVerdict(VerifyReport& r) {
  r.failures.clear();
  if (r.ranCvodes)
    checkReplay(r, "cvodes", r.cvodes, r.cvodesErrors, r.cvodesJointMomentRms, r.failures);
  if (r.ranIdas) checkReplay(r, "idas", r.idas, r.idasErrors, r.idasJointMomentRms, r.failures);
  if (r.ranCvodes && r.ranIdas) {
    for (const Metric& metric : {kMetrics[2], kMetrics[3]}) {
      const double value = r.cvodesIdasDifference.overall.*metric.value;
      if (within(value, r.thresholds.integratorDifference)) continue;
      const int worst = worstMuscle(r.cvodesIdasDifference, metric.value);
      r.failures.push_back(fmt::format(
          "cvodes and idas differ by {:.3g} in {} (worst muscle '{}'), more than {:.3g}: the "
          "replay itself is not reliable; tighten the integrator tolerances",
          value, metric.name, worst >= 0 ? r.muscleNames[worst] : "?",
          r.thresholds.integratorDifference));
    }
  }
  if (!r.ranCvodes && !r.ranIdas) r.failures.push_back("no integrator was run");
  r.pass = r.failures.empty();
}

}  // namespace musco
