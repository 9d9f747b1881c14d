#pragma once
// Problem files for the `musco solve` tests: the pendulum swing-up of examples/ and variants,
// written into a test's temporary folder with the model's absolute path.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "../cli/run_musco.hpp"
#include "io/table_reader.hpp"

namespace musco::test {

inline std::string pendulumModel() { return sourcePath("models/pendulum/single_pendulum.osim"); }

/// The swing-up: θ from 0 to π, at rest at both ends, in `time` (a TOML value), least effort.
/// `extra` is appended (more tables or goals).
inline std::string swingUpProblem(const std::string& time = "final = 2",
                                  const std::string& goals =
                                      "[goals.effort]\n"
                                      "type = \"control-effort\"\n",
                                  const std::string& extra = "") {
  return "[model]\nfile = \"" + pendulumModel() +
         "\"\n\n[transcription]\nscheme = \"hermite-simpson\"\nnum-intervals = 30\n\n"
         "[time]\ninitial = 0\n" +
         time +
         "\n\n[bounds]\n"
         "\"/jointset/pin/theta/value\" = { bounds = [-10, 10], initial = 0, final = "
         "3.141592653589793 }\n"
         "\"/jointset/pin/theta/speed\" = { bounds = [-50, 50], initial = 0, final = 0 }\n"
         "\"/forceset/tau\" = { bounds = [-1, 1] }\n\n" +
         goals +
         "\n[solver]\ntolerance = 1e-6\nconstraint-tolerance = 1e-8\nhessian = \"exact\"\n" + extra;
}

/// The hanging mass lifted by one muscle in minimum time (examples/hanging_mass_solve.toml):
/// `mode` explicit or implicit, `tendon` rigid or compliant; the [solver] table comes last, so
/// `extra` may add solver keys.
inline std::string hangingMassProblem(const std::string& mode, const std::string& tendon,
                                      const std::string& scheme = "hermite-simpson",
                                      const std::string& extra = "") {
  const bool compliant = tendon == "compliant";
  return "[model]\nfile = \"" + sourcePath("models/hanging_mass/hanging_mass.osim") +
         "\"\ntendon = \"" + tendon + "\"\n[dynamics]\nmode = \"" + mode +
         "\"\n[transcription]\nscheme = \"" + scheme +
         "\"\nnum-intervals = 40\n[time]\ninitial = 0\nfinal = [0.05, 1.0]\n[bounds]\n"
         "\"/jointset/joint/height/value\" = { bounds = [0.14, 0.16], initial = 0.15, final = "
         "0.14 }\n"
         "\"/jointset/joint/height/speed\" = { bounds = [-1, 1], initial = 0, final = 0 }\n"
         "\"/forceset/muscle\" = [0.01, 1]\n\"/forceset/muscle/activation\" = [0.01, 1]\n" +
         (compliant
              ? "\"/forceset/muscle/implicitderiv_normalized_tendon_force\" = { initial = 0 }\n"
              : "") +
         "[goals.time]\ntype = \"final-time\"\n[solver]\ntolerance = 1e-8\n"
         "constraint-tolerance = 1e-8\n" +
         extra;
}

/// A 1 kg block sliding on a horizontal rail (q̈ = x: one CoordinateActuator of 1 N, controls
/// within ±1000): the double integrator of the closed-form tests.
inline const char* kSliderModel = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="sliding_mass">
    <gravity>0 -9.81 0</gravity>
    <Ground name="ground" />
    <BodySet name="bodyset"><objects>
      <Body name="block"><mass>1</mass><mass_center>0 0 0</mass_center>
        <inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <SliderJoint name="slider">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>block_offset</socket_child_frame>
        <coordinates><Coordinate name="x"><default_value>0</default_value>
          <range>-10 10</range></Coordinate></coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="block_offset"><socket_parent>/bodyset/block</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </SliderJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>
      <CoordinateActuator name="push"><coordinate>x</coordinate><optimal_force>1</optimal_force>
        <min_control>-1000</min_control><max_control>1000</max_control></CoordinateActuator>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";

inline constexpr const char* kSliderValue = "/jointset/slider/x/value";
inline constexpr const char* kSliderSpeed = "/jointset/slider/x/speed";

/// The slider problem: `time` and `bounds` lines of those tables, then `goals`.
inline std::string sliderProblem(const TempDir& dir, const std::string& time,
                                 const std::string& bounds, const std::string& goals) {
  return "[model]\nfile = \"" + dir.write("slider.osim", kSliderModel) +
         "\"\n\n[transcription]\nnum-intervals = 10\n\n[time]\ninitial = 0\n" + time +
         "\n\n[bounds]\n" + bounds + "\n" + goals +
         "\n[solver]\ntolerance = 1e-10\nconstraint-tolerance = 1e-10\nhessian = \"exact\"\n";
}

/// A number of a solution's header (NaN when absent).
inline double headerNumber(const Table& t, const std::string& key) {
  return std::stod(t.metadataValue(key).value_or("nan"));
}

/// Solves `problem` (written as <name>.toml in `dir`) with `musco solve`, printing its summary;
/// the solution, or an empty table when musco did not exit 0 (reported as a failure).
inline Table solveProblem(const TempDir& dir, const std::string& name, const std::string& problem) {
  const std::string sol = dir.file(name + ".sto");
  const MuscoRun run =
      runMusco("solve " + dir.write(name + ".toml", problem) + " --output " + sol + " --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  if (run.exitCode != 0) return {};
  std::cout << run.out;
  return readTable(sol);
}

}  // namespace musco::test
