#include "ocp/ocp_problem.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {

OcpProblem::OcpProblem(double initialTime, double finalTime) : t0_(initialTime), tf_(finalTime) {
  if (!(finalTime > initialTime))
    throw Error(fmt::format("optimal control problem: final time {} must exceed initial time {}",
                            finalTime, initialTime));
}

int OcpProblem::add(VariableKind kind, VariableInfo info) {
  auto& list = variables_[static_cast<int>(kind)];
  list.push_back(std::move(info));
  return static_cast<int>(list.size()) - 1;
}
int OcpProblem::addState(VariableInfo info) { return add(VariableKind::State, std::move(info)); }
int OcpProblem::addControl(VariableInfo info) {
  return add(VariableKind::Control, std::move(info));
}
int OcpProblem::addAlgebraic(VariableInfo info) {
  return add(VariableKind::Algebraic, std::move(info));
}
int OcpProblem::addParameter(VariableInfo info) {
  if (info.initial || info.final)
    throw Error(fmt::format("parameter '{}': a parameter has one value, no initial or final bounds",
                            info.name));
  return add(VariableKind::Parameter, std::move(info));
}

int OcpProblem::setFreeFinalTime(Bounds finalTime) {
  if (finalTimeParameter_ >= 0) throw Error("optimal control problem: final time already free");
  if (!(finalTime.lower > t0_))
    throw Error(
        fmt::format("optimal control problem: the final time's lower bound {} must exceed "
                    "the initial time {}",
                    finalTime.lower, t0_));
  if (!(tf_ >= finalTime.lower && tf_ <= finalTime.upper))
    throw Error(
        fmt::format("optimal control problem: the final time's guess {} lies outside "
                    "[{}, {}]",
                    tf_, finalTime.lower, finalTime.upper));
  VariableInfo info;
  info.name = "final_time";
  info.bounds = finalTime;
  info.guess = tf_;
  finalTimeParameter_ = addParameter(info);
  return finalTimeParameter_;
}

int OcpProblem::offsetOf(VariableKind kind) const {
  switch (kind) {
    case VariableKind::State:
      return 0;
    case VariableKind::Control:
      return numStates();
    case VariableKind::Algebraic:
      return numStates() + numControls();
    case VariableKind::Parameter:
      return numStates() + numControls() + numAlgebraic();
  }
  return 0;
}

void OcpProblem::setMidpointCorrection(std::shared_ptr<const OcpFunction> function,
                                       std::vector<int> states) {
  if (!function || static_cast<int>(states.size()) != function->numOutputs())
    throw Error("midpoint correction: one state per output expected");
  for (int s : states)
    if (s < 0 || s >= numStates())
      throw Error(
          fmt::format("midpoint correction '{}': state {} does not exist", function->getName(), s));
  correction_ = {std::move(function), std::move(states)};
}

void OcpProblem::setDynamics(std::shared_ptr<const OcpFunction> dynamics) {
  dynamics_ = std::move(dynamics);
}

void OcpProblem::addPathConstraint(std::shared_ptr<const OcpFunction> g, std::vector<double> lower,
                                   std::vector<double> upper, bool atMidpoints) {
  path_.push_back({std::move(g), std::move(lower), std::move(upper), atMidpoints});
}
void OcpProblem::addPathConstraint(std::shared_ptr<const OcpFunction> g, bool atMidpoints) {
  const int m = g->numOutputs();
  addPathConstraint(std::move(g), std::vector<double>(m, 0.0), std::vector<double>(m, 0.0),
                    atMidpoints);
}
void OcpProblem::addCost(std::shared_ptr<const OcpFunction> integrand, double weight) {
  costs_.push_back({std::move(integrand), weight, false});
}
void OcpProblem::addEndpointCost(std::shared_ptr<const OcpFunction> cost, double weight) {
  costs_.push_back({std::move(cost), weight, true});
}
void OcpProblem::addEndpointConstraint(std::shared_ptr<const OcpFunction> v,
                                       std::vector<double> lower, std::vector<double> upper) {
  endpoint_.push_back({std::move(v), std::move(lower), std::move(upper)});
}
void OcpProblem::addEndpointConstraint(std::shared_ptr<const OcpFunction> v) {
  const int m = v->numOutputs();
  addEndpointConstraint(std::move(v), std::vector<double>(m, 0.0), std::vector<double>(m, 0.0));
}

std::vector<const OcpFunction*> OcpProblem::functions() const {
  std::vector<const OcpFunction*> all;
  if (dynamics_) all.push_back(dynamics_.get());
  for (const auto& c : path_) all.push_back(c.function.get());
  for (const auto& c : costs_) all.push_back(c.integrand.get());
  for (const auto& c : endpoint_) all.push_back(c.function.get());
  if (correction_.function) all.push_back(correction_.function.get());
  return all;
}

namespace {

void checkBounds(const std::string& what, const Bounds& b) {
  if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper)
    throw Error(fmt::format("{}: bounds [{}, {}] are not an interval", what, b.lower, b.upper));
}

void checkFunction(const std::string& what, const OcpFunction* f, int inputs, int outputs) {
  if (!f) throw Error(fmt::format("{}: no function", what));
  if (f->numInputs() != inputs || (outputs >= 0 && f->numOutputs() != outputs))
    throw Error(fmt::format("{} '{}': has {} inputs and {} outputs, expected {} and {}", what,
                            f->getName(), f->numInputs(), f->numOutputs(), inputs,
                            outputs >= 0 ? std::to_string(outputs) : std::string("any")));
}

void checkConstraintBounds(const std::string& what, const OcpFunction& f,
                           const std::vector<double>& lower, const std::vector<double>& upper) {
  if (static_cast<int>(lower.size()) != f.numOutputs() ||
      static_cast<int>(upper.size()) != f.numOutputs())
    throw Error(fmt::format("{} '{}': bounds have {} and {} entries, expected {}", what,
                            f.getName(), lower.size(), upper.size(), f.numOutputs()));
  for (int r = 0; r < f.numOutputs(); ++r)
    checkBounds(fmt::format("{} '{}' row {}", what, f.getName(), r), {lower[r], upper[r]});
}

}  // namespace

void OcpProblem::validate() const {
  const int nz = numPointVariables();
  for (int k = 0; k < kNumVariableKinds; ++k)
    for (const VariableInfo& v : variables_[k]) {
      const std::string what =
          fmt::format("{} '{}'", toString(static_cast<VariableKind>(k)), v.name);
      checkBounds(what, v.bounds);
      if (v.initial) checkBounds(what + " (initial)", *v.initial);
      if (v.final) checkBounds(what + " (final)", *v.final);
    }
  if (numStates() > 0 || dynamics_) checkFunction("dynamics", dynamics_.get(), nz, numStates());
  if (finalTimeParameter_ >= 0)
    for (const OcpFunction* f : functions())
      if (f->dependsOnTime())
        throw Error(
            fmt::format("'{}' depends on time, which the final time being free does not "
                        "allow",
                        f->getName()));
  for (const auto& c : path_) {
    checkFunction("path constraint", c.function.get(), nz, -1);
    checkConstraintBounds("path constraint", *c.function, c.lower, c.upper);
  }
  for (const auto& c : costs_) {
    checkFunction(c.endpoint ? "endpoint cost" : "cost", c.integrand.get(),
                  c.endpoint ? 2 * nz : nz, 1);
    if (!std::isfinite(c.weight))
      throw Error(fmt::format("cost '{}': weight is not finite", c.integrand->getName()));
  }
  for (const auto& c : endpoint_) {
    checkFunction("endpoint constraint", c.function.get(), 2 * nz, -1);
    checkConstraintBounds("endpoint constraint", *c.function, c.lower, c.upper);
  }
}

}  // namespace musco
