// prepareInverse notes the muscles whose rigid-tendon fiber length leaves DeGrooteFregly2016's
// range 0.2–1.8 l_opt on the grid: rajagopal80's tfl_r and tfl_l (2.9–3.2 l_opt, the muscles
// that make its implicit-tendon problem infeasible), nothing on gait10dof18musc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"

namespace musco {
namespace {

std::string fiberLengthNote(const InverseCase& c) {
  for (const std::string& note : c.notes)
    if (note.find("leave the fiber-length range") != std::string::npos) return note;
  return std::string();
}

TEST(FiberLengthNote, Rajagopal80NamesBothTfl) {
  const std::string note = fiberLengthNote(*prepareInverse(test::rajagopal80Study()));
  std::printf("%s\n", note.c_str());
  EXPECT_EQ(note.rfind("2 muscle(s) leave the fiber-length range 0.2–1.8 l_opt", 0), 0u) << note;
  EXPECT_NE(note.find("tfl_r 2."), std::string::npos) << note;
  EXPECT_NE(note.find("tfl_l 2."), std::string::npos) << note;
}

TEST(FiberLengthNote, NoneOnGait10dof18musc) {
  EXPECT_EQ(fiberLengthNote(*prepareInverse(test::gait10dof18muscCycle())), "");
}

}  // namespace
}  // namespace musco
