#pragma once
// The unbroken inputs the hostile cases break one piece at a time: the io tests' tiny model
// (two bodies, a pin and a custom joint with a coupler, one Millard muscle and one
// CoordinateActuator), a 0.2 s kinematics table for it, and ground reaction forces on body b.
#include <cmath>
#include <stdexcept>
#include <string>

#include "../io/osim_tiny_model.hpp"

namespace musco::test {

inline const char* const kHostileModel = kTinyModel;

/// Options that make `musco inverse` on the tiny model fast and feasible (its compliant tendon
/// is too short for the motion: m's fiber would reach 4.2 l_opt).
inline const char* const kHostileInverseOptions =
    " --reserves 100 --tendon rigid --mesh-interval 0.05 --tolerance 1e-3 --quiet";

/// `text` with the first `from` replaced by `to` (which must exist).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replaced: no '" + from + "'");
  return text.replace(at, from.size(), to);
}

/// kHostileModel cut just before the first `marker` (a truncated file).
inline std::string modelCutAt(const std::string& marker) {
  const std::string text = kHostileModel;
  const size_t at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("modelCutAt: no '" + marker + "'");
  return text.substr(0, at);
}

inline std::string kinematicsHeader(int rows) {
  return "tiny kinematics\nversion=1\nnRows=" + std::to_string(rows) +
         "\nnColumns=3\ninDegrees=no\nendheader\ntime\tq1\tq2\n";
}

/// 21 rows, 0 to 0.2 s: q1 = 0.3 sin(10 t), q2 = 0.2 cos(10 t).
inline std::string hostileKinematicsRows() {
  std::string rows;
  char line[96];
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.01 * i;
    std::snprintf(line, sizeof line, "%.2f\t%.9f\t%.9f\n", t, 0.3 * std::sin(10 * t),
                  0.2 * std::cos(10 * t));
    rows += line;
  }
  return rows;
}

inline std::string hostileKinematics() { return kinematicsHeader(21) + hostileKinematicsRows(); }

inline std::string hostileGrfTable() {
  std::string text =
      "grf\nversion=1\nnRows=21\nnColumns=7\ninDegrees=no\nendheader\n"
      "time\tf_vx\tf_vy\tf_vz\tf_px\tf_py\tf_pz\n";
  char line[96];
  for (int i = 0; i <= 20; ++i) {
    std::snprintf(line, sizeof line, "%.2f\t1\t%.3f\t0\t0\t0\t0\n", 0.01 * i, 5.0 + i);
    text += line;
  }
  return text;
}

inline std::string hostileLoadsXml(const std::string& body = "b",
                                   const std::string& datafile = "grf.mot") {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ExternalLoads name="loads">
    <objects>
      <ExternalForce name="plate">
        <applied_to_body>)" +
         body + R"(</applied_to_body>
        <force_expressed_in_body>ground</force_expressed_in_body>
        <point_expressed_in_body>ground</point_expressed_in_body>
        <force_identifier>f_v</force_identifier>
        <point_identifier>f_p</point_identifier>
      </ExternalForce>
    </objects>
    <datafile>)" +
         datafile + R"(</datafile>
  </ExternalLoads>
</OpenSimDocument>
)";
}

}  // namespace musco::test
