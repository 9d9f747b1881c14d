#include <gtest/gtest.h>

#include "common/error.hpp"
#include "ocp/sparsity.hpp"
#include "test_problems.hpp"

namespace musco::testing {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no exception";
}

TEST(OcpProblem, OffsetsAndFunctionList) {
  const OcpProblem p = nonlinearProblem();
  EXPECT_EQ(p.numPointVariables(), 5);
  EXPECT_EQ(p.offsetOf(VariableKind::State), 0);
  EXPECT_EQ(p.offsetOf(VariableKind::Control), 3);
  EXPECT_EQ(p.offsetOf(VariableKind::Algebraic), 4);
  EXPECT_EQ(p.functions().size(), 6u);
  EXPECT_NO_THROW(p.validate());
}

TEST(OcpProblem, ValidateNamesTheProblem) {
  OcpProblem p = doubleIntegrator();
  p.addPathConstraint(std::make_shared<SumOfSquares>("wrong size", 4, std::vector<SquaredTerm>{}));
  EXPECT_EQ(messageOf([&] { p.validate(); }),
            "path constraint 'wrong size': has 4 inputs and 1 outputs, expected 3 and any");

  OcpProblem q = doubleIntegrator();
  q.addControl({"w", {2.0, 1.0}, {}, {}, 0.0});
  EXPECT_EQ(messageOf([&] { q.validate(); }), "control 'w': bounds [2, 1] are not an interval");

  OcpProblem r(0.0, 1.0);
  r.addState({"x", {}, {}, {}, 0.0});
  EXPECT_EQ(messageOf([&] { r.validate(); }), "dynamics: no function");

  OcpProblem s = doubleIntegrator();
  s.addEndpointConstraint(
      std::make_shared<LinearFunction>("link", 6, 1, std::vector<LinearTerm>{{0, 0, 1.0}}),
      {0.0, 0.0}, {0.0});
  EXPECT_EQ(messageOf([&] { s.validate(); }),
            "endpoint constraint 'link': bounds have 2 and 1 entries, expected 1");
  EXPECT_EQ(messageOf([] { OcpProblem(1.0, 1.0); }),
            "optimal control problem: final time 1 must exceed initial time 1");
}

TEST(Sparsity, PatternsAreValidated) {
  EXPECT_EQ(checkPattern({{0, 0}, {1, 0}}, 2, 1, true), "");
  EXPECT_EQ(checkPattern({{0, 1}}, 2, 2, true), "entry (0, 1) above the diagonal");
  EXPECT_EQ(checkPattern({{0, 0}, {0, 0}}, 1, 1, false), "entry (0, 0) repeated");
  EXPECT_EQ(checkPattern({{2, 0}}, 2, 1, false), "entry (2, 0) outside 2 x 1");
  EXPECT_EQ(messageOf([] {
              LinearFunction("dup", 2, 1, {{0, 1, 1.0}, {0, 1, 2.0}});
            }),
            "function 'dup': Jacobian pattern: entry (0, 1) repeated");
  EXPECT_EQ(denseLowerTriangle({3, 1}).size(), 3u);
}

}  // namespace
}  // namespace musco::testing
