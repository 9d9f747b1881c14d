// prepareInverse notes the muscles whose rigid-tendon fiber length leaves DeGrooteFregly2016's
// range 0.2–1.8 l_opt on the grid: rajagopal80's tfl_r and tfl_l (2.9–3.2 l_opt, the muscles
// that make its implicit-tendon problem infeasible), nothing on gait10dof18musc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "inverse/inverse_pipeline.hpp"

namespace musco {
namespace {

std::string fiberLengthNote(const InverseCase& c) {
  for (const std::string& note : c.notes)
    if (note.find("leave the fiber-length range") != std::string::npos) return note;
  return std::string();
}

TEST(FiberLengthNote, Rajagopal80NamesBothTfl) {
  const std::string root = MUSCO_SOURCE_DIR;
  InverseOptions o;  // examples/rajagopal80_inverse.toml
  o.model = root + "/models/rajagopal80/subject_walk_armless.osim";
  o.kinematics = root + "/data/rajagopal80/coordinates.sto";
  o.externalLoads = root + "/data/rajagopal80/grf_walk.xml";
  o.filterHz = 6;
  o.allowExtraColumns = true;
  o.tendon = TendonChoice::Rigid;
  o.activeWidthScale = 1.5;
  o.ignorePassive = true;
  o.reserves = 1;
  o.t0 = 0.81;
  o.t1 = 1.79;
  o.progress = false;
  const std::string note = fiberLengthNote(*prepareInverse(o));
  std::printf("%s\n", note.c_str());
  EXPECT_EQ(note.rfind("2 muscle(s) leave the fiber-length range 0.2–1.8 l_opt", 0), 0u) << note;
  EXPECT_NE(note.find("tfl_r 2."), std::string::npos) << note;
  EXPECT_NE(note.find("tfl_l 2."), std::string::npos) << note;
}

TEST(FiberLengthNote, NoneOnGait10dof18musc) {
  const std::string root = MUSCO_SOURCE_DIR;
  InverseOptions o;  // examples/gait10dof18musc_inverse.toml
  o.model = root + "/models/gait10dof18musc/subject01.osim";
  o.kinematics = root + "/data/gait10dof18musc/subject01_walk_IK.mot";
  o.externalLoads = root + "/data/gait10dof18musc/subject01_walk_grf.xml";
  o.filterHz = 6;
  o.reserves = 10;
  o.t0 = 0.62;
  o.t1 = 1.85;
  o.progress = false;
  EXPECT_EQ(fiberLengthNote(*prepareInverse(o)), "");
}

}  // namespace
}  // namespace musco
