#include "transcription/transcription.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "common/error.hpp"
#include "common/parallel_for.hpp"
#include "ocp/time_scaled_function.hpp"
#include "transcription/hermite_simpson.hpp"
#include "transcription/trapezoidal.hpp"

namespace musco {

namespace {

std::vector<StencilInfo> infosOf(const SchemeDefinition& scheme) {
  std::vector<StencilInfo> infos;
  for (const IntervalStencil& s : scheme.stencils) infos.push_back(s.info);
  return infos;
}

// Assigns one merged index per distinct (row, col), in order of first appearance. Hashed instead
// of a std::map: rajagopal80's precompute (~93 000 entries) 38 -> 36 ms, gait10dof18musc 14 ->
// 12 ms (medians of 7, interleaved).
class EntryMap {
 public:
  int operator()(int row, int col) {
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(row)) << 32) |
                              static_cast<std::uint32_t>(col);
    auto [it, inserted] = index_.try_emplace(key, static_cast<int>(rows.size()));
    if (inserted) {
      rows.push_back(row);
      cols.push_back(col);
    }
    return it->second;
  }
  std::vector<int> rows, cols;

 private:
  std::unordered_map<std::uint64_t, int> index_;
};

}  // namespace

IntervalStencil stencil(const std::string& name, VariableKind kind, std::vector<double> variable,
                        std::vector<double> dynamics) {
  IntervalStencil s;
  s.info.name = name;
  s.info.kind = kind;
  s.variable = std::move(variable);
  s.dynamics = std::move(dynamics);
  return s;
}

Transcription::Transcription(const OcpProblem& problem, const TranscriptionOptions& options,
                             SchemeDefinition scheme)
    : problem_(problem),
      scheme_(options.scheme),
      mesh_(Mesh::create(options, problem.getInitialTime(), problem.getFinalTime())),
      definition_(std::move(scheme)),
      layout_((problem.validate(), problem), mesh_.numIntervals, definition_.pointsPerInterval,
              infosOf(definition_)),
      times_(mesh_.gridTimes()) {
  const int P = definition_.pointsPerInterval;
  MUSCO_ASSERT(mesh_.pointsPerInterval == P);
  MUSCO_ASSERT(static_cast<int>(definition_.quadrature.size()) == P + 1);
  for (const IntervalStencil& s : definition_.stencils) {
    MUSCO_ASSERT(static_cast<int>(s.variable.size()) == P + 1);
    MUSCO_ASSERT(s.dynamics.empty() || (static_cast<int>(s.dynamics.size()) == P + 1 &&
                                        s.info.kind == VariableKind::State));
  }
  const std::vector<double>& expected = problem.getGridTimes();
  if (!expected.empty()) {
    bool same = expected.size() == times_.size();
    for (size_t k = 0; same && k < times_.size(); ++k)
      same = std::abs(expected[k] - times_[k]) <= 1e-12 * std::max(1.0, std::abs(times_[k]));
    if (!same)
      throw Error(fmt::format(
          "transcription: the problem was built on {} grid points, the {} transcription with {} "
          "intervals uses {}",
          expected.size(), toString(scheme_), mesh_.numIntervals, times_.size()));
  }
  // A free final time: the stencils and weights stay those of the guess, the dynamics and cost
  // integrands are scaled by (t_f − t_0)/(t_f,guess − t_0) (ocp/time_scaled_function.hpp).
  dynamics_ = problem.getDynamics();
  for (const CostTerm& c : problem.getCosts()) costFunctions_.push_back(c.integrand.get());
  if (problem.hasFreeFinalTime()) {
    const int column = problem.offsetOf(VariableKind::Parameter) + problem.getFinalTimeParameter();
    auto scaled = [&](const std::shared_ptr<const OcpFunction>& f) {
      owned_.push_back(std::make_shared<TimeScaledFunction>(f, column, problem.getInitialTime(),
                                                            problem.getFinalTime()));
      return owned_.back().get();
    };
    if (problem.getDynamics()) {
      // The problem owns it; wrap a non-owning alias.
      dynamics_ = scaled(
          std::shared_ptr<const OcpFunction>(std::shared_ptr<void>(), problem.getDynamics()));
    }
    for (size_t c = 0; c < problem.getCosts().size(); ++c)
      if (!problem.getCosts()[c].endpoint)  // an endpoint cost is not integrated
        costFunctions_[c] = scaled(problem.getCosts()[c].integrand);
  }
  quadrature_.assign(layout_.numGridPoints(), 0.0);
  for (int i = 1; i <= mesh_.numIntervals; ++i)
    for (int p = 0; p <= P; ++p)
      quadrature_[layout_.gridOfInterval(i, p)] += definition_.quadrature[p];
  buildSlots();
  buildJacobian();
  buildHessian();
  for (size_t s = 0; s < slots_.size(); ++s)
    if (s == 0 || slots_[s].grid != slots_[s - 1].grid) itemBegin_.push_back(static_cast<int>(s));
  itemBegin_.push_back(static_cast<int>(slots_.size()));
  const int items = static_cast<int>(itemBegin_.size()) - 1;
  pool_ = std::make_unique<WorkerPool>(std::max(
      1, std::min(options.threads > 0 ? options.threads : defaultTranscriptionThreads(), items)));
}

int defaultTranscriptionThreads() { return std::min(defaultWorkerCount(), 8); }

template <class Evaluate>
void Transcription::forEachSlot(Evaluate&& evaluate) const {
  auto body = [&](int item, int) {
    for (int s = itemBegin_[item]; s < itemBegin_[item + 1]; ++s) evaluate(slots_[s], s);
  };
  pool_->run(static_cast<int>(itemBegin_.size()) - 1, body);
}

void Transcription::buildSlots() {
  const auto& path = problem_.getPathConstraints();
  const auto& costs = problem_.getCosts();
  const auto& endpoint = problem_.getEndpointConstraints();
  for (int k = 0; k < layout_.numGridPoints(); ++k) {
    if (problem_.numStates() > 0) slots_.push_back({SlotKind::Dynamics, dynamics_, 0, k, -1});
    for (size_t c = 0; c < path.size(); ++c)
      if (layout_.pathRow(static_cast<int>(c), k) >= 0)
        slots_.push_back({SlotKind::Path, path[c].function.get(), static_cast<int>(c), k,
                          layout_.pathRow(static_cast<int>(c), k)});
    for (size_t c = 0; c < costs.size(); ++c) {
      if (costs[c].endpoint) continue;
      Slot slot{SlotKind::Cost, costFunctions_[c], static_cast<int>(c), k, -1};
      slot.costScale = costs[c].weight * quadrature_[k];
      slots_.push_back(slot);
    }
  }
  for (size_t c = 0; c < costs.size(); ++c)
    if (costs[c].endpoint) {
      Slot slot{SlotKind::Cost, costFunctions_[c], static_cast<int>(c), -1, -1};
      slot.costScale = costs[c].weight;
      slots_.push_back(slot);
    }
  for (size_t e = 0; e < endpoint.size(); ++e)
    slots_.push_back({SlotKind::Endpoint, endpoint[e].function.get(), static_cast<int>(e), -1,
                      layout_.endpointRow(static_cast<int>(e))});
  if (const MidpointCorrection* correction = problem_.getMidpointCorrection()) {
    int hermite = -1;
    for (size_t s = 0; s < definition_.stencils.size(); ++s)
      if (definition_.stencils[s].takesMidpointCorrection) hermite = static_cast<int>(s);
    if (hermite >= 0)
      for (int i = 1; i <= layout_.numIntervals(); ++i)
        slots_.push_back({SlotKind::Correction, correction->function.get(), 0,
                          layout_.gridOfInterval(i, 1), layout_.stencilRow(i, hermite), i - 1});
  }
  for (Slot& slot : slots_) {
    const int nj = static_cast<int>(slot.function->getJacobianPattern().size());
    if (slot.kind == SlotKind::Cost) {
      slot.jacobianOffset = gradientSourceSize_;
      gradientSourceSize_ += nj;
    } else {
      slot.jacobianOffset = jacobianSourceSize_;
      jacobianSourceSize_ += nj;
    }
    if (!slot.function->getHessianPattern().empty()) {
      slot.hessianOffset = hessianSourceSize_;
      hessianSourceSize_ += static_cast<int>(slot.function->getHessianPattern().size());
    }
  }
}

int Transcription::globalVariable(const Slot& slot, int local) const {
  if (slot.grid >= 0) return layout_.pointOffset(slot.grid) + local;
  const int nz = layout_.numPointVariables();
  return local < nz ? local : layout_.pointOffset(layout_.numGridPoints() - 1) + local - nz;
}

void Transcription::buildJacobian() {
  EntryMap entries;
  std::vector<std::pair<int, double>> constants;
  std::vector<int> dynamicsSlot(layout_.numGridPoints(), -1);
  for (size_t s = 0; s < slots_.size(); ++s) {
    const Slot& slot = slots_[s];
    if (slot.kind == SlotKind::Dynamics) dynamicsSlot[slot.grid] = static_cast<int>(s);
    if (slot.kind == SlotKind::Cost) {
      const SparsityPattern& pattern = slot.function->getJacobianPattern();
      for (size_t n = 0; n < pattern.size(); ++n)
        gradientScatter_.push_back({slot.jacobianOffset + static_cast<int>(n),
                                    globalVariable(slot, pattern[n].col), slot.costScale});
    }
    if (slot.kind == SlotKind::Correction) {
      const std::vector<int>& states = problem_.getMidpointCorrection()->states;
      const SparsityPattern& pattern = slot.function->getJacobianPattern();
      for (size_t n = 0; n < pattern.size(); ++n)
        jacobianScatter_.push_back(
            {slot.jacobianOffset + static_cast<int>(n),
             entries(slot.row + states[pattern[n].row], globalVariable(slot, pattern[n].col)),
             -1.0});
      continue;
    }
    if (slot.kind != SlotKind::Path && slot.kind != SlotKind::Endpoint) continue;
    const SparsityPattern& pattern = slot.function->getJacobianPattern();
    for (size_t n = 0; n < pattern.size(); ++n) {
      // An entry that is zero at this grid point whatever x is stays out of the pattern: MUMPS
      // would otherwise order and factorize it at every iteration (the rajagopal80 study: the
      // gastrocnemii's moment arms about the pelvis and hip coordinates are zero at 38 to 91 of
      // the 99 grid points and a fraction of a millimetre at the others: 1482 force-balance
      // entries, a quarter of each factorization's flops; docs/scaling.md).
      if (slot.grid >= 0 && slot.function->jacobianEntryVanishesAt(slot.grid, static_cast<int>(n)))
        continue;
      jacobianScatter_.push_back(
          {slot.jacobianOffset + static_cast<int>(n),
           entries(slot.row + pattern[n].row, globalVariable(slot, pattern[n].col)), 1.0});
    }
  }

  // Dynamics Jacobian entries grouped by output row (state j).
  std::vector<std::vector<int>> entriesOfState(problem_.numStates());
  if (problem_.numStates() > 0) {
    const SparsityPattern& pattern = dynamics_->getJacobianPattern();
    for (size_t n = 0; n < pattern.size(); ++n)
      entriesOfState[pattern[n].row].push_back(static_cast<int>(n));
  }
  const int nx = problem_.numStates();
  for (int i = 1; i <= layout_.numIntervals(); ++i)
    for (int s = 0; s < layout_.numStencils(); ++s) {
      const IntervalStencil& stencil = definition_.stencils[s];
      for (int j = 0; j < layout_.numOf(stencil.info.kind); ++j) {
        const int row = layout_.stencilRow(i, s) + j;
        for (int p = 0; p <= definition_.pointsPerInterval; ++p) {
          const int k = layout_.gridOfInterval(i, p);
          if (stencil.variable[p] != 0) {
            const int col = layout_.variable(stencil.info.kind, k, j);
            constants.push_back({entries(row, col), stencil.variable[p]});
            stencilVariableTerms_.push_back({row, col, stencil.variable[p]});
          }
          if (stencil.dynamics.empty() || stencil.dynamics[p] == 0) continue;
          stencilDynamicsTerms_.push_back({row, k * nx + j, stencil.dynamics[p]});
          dynamicsWeights_.push_back({row, k * nx + j, stencil.dynamics[p]});
          const Slot& dyn = slots_[dynamicsSlot[k]];
          const SparsityPattern& pattern = dyn.function->getJacobianPattern();
          for (int n : entriesOfState[j])
            jacobianScatter_.push_back({dyn.jacobianOffset + n,
                                        entries(row, globalVariable(dyn, pattern[n].col)),
                                        stencil.dynamics[p]});
        }
      }
    }
  jacobianRows_ = std::move(entries.rows);
  jacobianCols_ = std::move(entries.cols);
  jacobianBase_.assign(jacobianRows_.size(), 0.0);
  for (const auto& [destination, value] : constants) jacobianBase_[destination] += value;
  for (const LinearTerm& t : stencilVariableTerms_) stencilRows_.push_back(t.row);
  for (const LinearTerm& t : stencilDynamicsTerms_) stencilRows_.push_back(t.row);
  std::sort(stencilRows_.begin(), stencilRows_.end());
  stencilRows_.erase(std::unique(stencilRows_.begin(), stencilRows_.end()), stencilRows_.end());
}

void Transcription::buildHessian() {
  EntryMap entries;
  for (const Slot& slot : slots_) {
    const SparsityPattern& pattern = slot.function->getHessianPattern();
    for (size_t n = 0; n < pattern.size(); ++n) {
      const int row = globalVariable(slot, pattern[n].row);
      const int col = globalVariable(slot, pattern[n].col);
      MUSCO_ASSERT(row >= col);
      hessianScatter_.push_back({slot.hessianOffset + static_cast<int>(n), entries(row, col), 1.0});
    }
  }
  hessianRows_ = std::move(entries.rows);
  hessianCols_ = std::move(entries.cols);
}

Transcription::Workspace Transcription::createWorkspace() const {
  Workspace ws;
  ws.endpointZ.assign(2 * layout_.numPointVariables(), 0.0);
  ws.dynamicsValues.assign(static_cast<size_t>(layout_.numGridPoints()) * problem_.numStates(),
                           0.0);
  ws.hessianWeights = ws.dynamicsValues;
  ws.jacobianSource.assign(jacobianSourceSize_, 0.0);
  ws.gradientSource.assign(gradientSourceSize_, 0.0);
  ws.hessianSource.assign(hessianSourceSize_, 0.0);
  ws.costValues.assign(slots_.size(), 0.0);
  if (const MidpointCorrection* c = problem_.getMidpointCorrection()) {
    ws.correctionValues.assign(c->states.size() * layout_.numIntervals(), 0.0);
    ws.correctionWeights = ws.correctionValues;
  }
  return ws;
}

PointContext Transcription::context(const Slot& slot) const {
  if (slot.grid < 0) return {-1, mesh_.finalTime, false};
  return {slot.grid, times_[slot.grid], layout_.isMidpoint(slot.grid)};
}

const double* Transcription::pointOf(const Workspace& ws, const Slot& slot, const double* x) const {
  return slot.grid >= 0 ? x + layout_.pointOffset(slot.grid) : ws.endpointZ.data();
}

void Transcription::prepareEndpoints(Workspace& ws, const double* x) const {
  const int nz = layout_.numPointVariables();
  std::copy(x, x + nz, ws.endpointZ.begin());
  const double* last = x + layout_.pointOffset(layout_.numGridPoints() - 1);
  std::copy(last, last + nz, ws.endpointZ.begin() + nz);
}

void Transcription::getVariableBounds(double* lower, double* upper) const {
  const int last = layout_.numGridPoints() - 1;
  for (int k = 0; k <= last; ++k)
    for (int kind = 0; kind < kNumVariableKinds; ++kind) {
      const auto& vars = problem_.getVariables(static_cast<VariableKind>(kind));
      for (size_t j = 0; j < vars.size(); ++j) {
        Bounds b = vars[j].bounds;
        if (k == 0 && vars[j].initial) b = *vars[j].initial;
        if (k == last && vars[j].final) b = *vars[j].final;
        if (vars[j].midpointOnly && !layout_.isMidpoint(k)) b = Bounds::fixed(0.0);
        const int index = layout_.variable(static_cast<VariableKind>(kind), k, static_cast<int>(j));
        lower[index] = b.lower;
        upper[index] = b.upper;
      }
    }
}

void Transcription::getConstraintBounds(double* lower, double* upper) const {
  std::fill(lower, lower + numConstraints(), 0.0);  // stencil rows are equalities
  std::fill(upper, upper + numConstraints(), 0.0);
  for (const Slot& slot : slots_) {
    const std::vector<double>* lo = nullptr;
    const std::vector<double>* up = nullptr;
    if (slot.kind == SlotKind::Path) {
      lo = &problem_.getPathConstraints()[slot.index].lower;
      up = &problem_.getPathConstraints()[slot.index].upper;
    } else if (slot.kind == SlotKind::Endpoint) {
      lo = &problem_.getEndpointConstraints()[slot.index].lower;
      up = &problem_.getEndpointConstraints()[slot.index].upper;
    } else {
      continue;
    }
    std::copy(lo->begin(), lo->end(), lower + slot.row);
    std::copy(up->begin(), up->end(), upper + slot.row);
  }
}

Eigen::VectorXd Transcription::initialGuess() const {
  Eigen::VectorXd x(numVariables());
  for (int k = 0; k < layout_.numGridPoints(); ++k)
    for (int kind = 0; kind < kNumVariableKinds; ++kind) {
      const auto& vars = problem_.getVariables(static_cast<VariableKind>(kind));
      for (size_t j = 0; j < vars.size(); ++j)
        x[layout_.variable(static_cast<VariableKind>(kind), k, static_cast<int>(j))] =
            vars[j].guess;
    }
  return x;
}

Eigen::VectorXd Transcription::packTrajectory(const Eigen::MatrixXd& trajectory) const {
  const int nz = layout_.numPointVariables();
  if (trajectory.rows() != layout_.numGridPoints() || trajectory.cols() != nz)
    throw Error(fmt::format("transcription: trajectory is {} x {}, expected {} x {}",
                            trajectory.rows(), trajectory.cols(), layout_.numGridPoints(), nz));
  Eigen::VectorXd x(numVariables());
  for (int k = 0; k < layout_.numGridPoints(); ++k)
    x.segment(layout_.pointOffset(k), nz) = trajectory.row(k).transpose();
  return x;
}

Eigen::MatrixXd Transcription::unpackTrajectory(const double* x) const {
  const int nz = layout_.numPointVariables();
  Eigen::MatrixXd trajectory(layout_.numGridPoints(), nz);
  for (int k = 0; k < layout_.numGridPoints(); ++k)
    for (int j = 0; j < nz; ++j) trajectory(k, j) = x[layout_.pointOffset(k) + j];
  return trajectory;
}

double Transcription::calcObjective(Workspace& ws, const double* x) const {
  prepareEndpoints(ws, x);
  forEachSlot([&](const Slot& slot, int s) {
    if (slot.kind == SlotKind::Cost)
      slot.function->calc(context(slot), pointOf(ws, slot, x), &ws.costValues[s]);
  });
  double sum = 0;
  for (size_t s = 0; s < slots_.size(); ++s)
    if (slots_[s].kind == SlotKind::Cost) sum += slots_[s].costScale * ws.costValues[s];
  return sum;
}

void Transcription::calcObjectiveTerms(Workspace& ws, const double* x, double* terms) const {
  calcObjective(ws, x);
  std::fill(terms, terms + problem_.getCosts().size(), 0.0);
  for (size_t s = 0; s < slots_.size(); ++s)
    if (slots_[s].kind == SlotKind::Cost)
      terms[slots_[s].index] += slots_[s].costScale * ws.costValues[s];
}

void Transcription::calcGradient(Workspace& ws, const double* x, double* gradient) const {
  prepareEndpoints(ws, x);
  forEachSlot([&](const Slot& slot, int) {
    if (slot.kind == SlotKind::Cost)
      slot.function->calcJacobian(context(slot), pointOf(ws, slot, x),
                                  ws.gradientSource.data() + slot.jacobianOffset);
  });
  std::fill(gradient, gradient + numVariables(), 0.0);
  for (const Scatter& s : gradientScatter_)
    gradient[s.destination] += s.scale * ws.gradientSource[s.source];
}

void Transcription::calcConstraints(Workspace& ws, const double* x, double* g) const {
  const int nx = problem_.numStates();
  const MidpointCorrection* correction = problem_.getMidpointCorrection();
  const size_t nc = correction ? correction->states.size() : 0;
  prepareEndpoints(ws, x);
  forEachSlot([&](const Slot& slot, int) {
    switch (slot.kind) {
      case SlotKind::Dynamics:
        slot.function->calc(context(slot), pointOf(ws, slot, x),
                            ws.dynamicsValues.data() + static_cast<size_t>(slot.grid) * nx);
        break;
      case SlotKind::Path:
      case SlotKind::Endpoint:
        slot.function->calc(context(slot), pointOf(ws, slot, x), g + slot.row);
        break;
      case SlotKind::Correction:
        slot.function->calc(context(slot), pointOf(ws, slot, x),
                            ws.correctionValues.data() + slot.correction * nc);
        break;
      case SlotKind::Cost:
        break;
    }
  });
  for (int row : stencilRows_) g[row] = 0.0;
  for (const LinearTerm& t : stencilVariableTerms_) g[t.row] += t.coefficient * x[t.source];
  for (const LinearTerm& t : stencilDynamicsTerms_)
    g[t.row] += t.coefficient * ws.dynamicsValues[t.source];
  for (const Slot& slot : slots_) {
    if (slot.kind != SlotKind::Correction) continue;
    const double* values = ws.correctionValues.data() + slot.correction * nc;
    for (size_t j = 0; j < nc; ++j) g[slot.row + correction->states[j]] -= values[j];
  }
}

void Transcription::calcJacobian(Workspace& ws, const double* x, double* values) const {
  prepareEndpoints(ws, x);
  forEachSlot([&](const Slot& slot, int) {
    if (slot.kind != SlotKind::Cost)
      slot.function->calcJacobian(context(slot), pointOf(ws, slot, x),
                                  ws.jacobianSource.data() + slot.jacobianOffset);
  });
  std::copy(jacobianBase_.begin(), jacobianBase_.end(), values);
  for (const Scatter& s : jacobianScatter_)
    values[s.destination] += s.scale * ws.jacobianSource[s.source];
}

void Transcription::calcHessian(Workspace& ws, const double* x, double objectiveFactor,
                                const double* lambda, double* values) const {
  const int nx = problem_.numStates();
  std::fill(ws.hessianWeights.begin(), ws.hessianWeights.end(), 0.0);
  for (const Scatter& s : dynamicsWeights_)
    ws.hessianWeights[s.destination] += s.scale * lambda[s.source];
  prepareEndpoints(ws, x);
  forEachSlot([&](const Slot& slot, int) {
    if (slot.hessianOffset < 0) return;
    double* out = ws.hessianSource.data() + slot.hessianOffset;
    const double* z = pointOf(ws, slot, x);
    switch (slot.kind) {
      case SlotKind::Dynamics:
        slot.function->calcHessian(
            context(slot), z, ws.hessianWeights.data() + static_cast<size_t>(slot.grid) * nx, out);
        break;
      case SlotKind::Path:
      case SlotKind::Endpoint:
        slot.function->calcHessian(context(slot), z, lambda + slot.row, out);
        break;
      case SlotKind::Cost: {
        const double weight = objectiveFactor * slot.costScale;
        slot.function->calcHessian(context(slot), z, &weight, out);
        break;
      }
      case SlotKind::Correction: {
        const std::vector<int>& states = problem_.getMidpointCorrection()->states;
        double* weights = ws.correctionWeights.data() + slot.correction * states.size();
        for (size_t j = 0; j < states.size(); ++j) weights[j] = -lambda[slot.row + states[j]];
        slot.function->calcHessian(context(slot), z, weights, out);
        break;
      }
    }
  });
  std::fill(values, values + numHessianNonzeros(), 0.0);
  for (const Scatter& s : hessianScatter_) values[s.destination] += ws.hessianSource[s.source];
}

std::unique_ptr<Transcription> createTranscription(const OcpProblem& problem,
                                                   const TranscriptionOptions& options) {
  if (options.scheme == Scheme::Trapezoidal) return std::make_unique<Trapezoidal>(problem, options);
  return std::make_unique<HermiteSimpson>(problem, options);
}

std::vector<double> Transcription::calcGridTimes(const double* x) const {
  if (!problem_.hasFreeFinalTime()) return times_;
  const double t0 = problem_.getInitialTime();
  const double tf =
      x[layout_.variable(VariableKind::Parameter, 0, problem_.getFinalTimeParameter())];
  const double stretch = (tf - t0) / (problem_.getFinalTime() - t0);
  std::vector<double> times(times_.size());
  for (size_t k = 0; k < times.size(); ++k) times[k] = t0 + (times_[k] - t0) * stretch;
  return times;
}

}  // namespace musco
