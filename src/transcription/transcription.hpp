#pragma once
// Direct collocation of an OcpProblem into a sparse NLP (theory guide, "Direct collocation";
// Drake's MultipleShooting / Moco's CasOC: a non-virtual interface, architecture.md habit 4).
// The base owns the mesh, the layout (NlpLayout) and the bounds, and assembles the NLP from
// per-grid-point evaluations; it never differentiates anything itself. A scheme supplies only
//   - P, the grid points per interval,
//   - its interval stencils: linear rows over the local points p = 0..P of interval i,
//       Σ_p a_p η_j(k_p) + Σ_p b_p f_j(z_{k_p}) = 0   (b ≠ 0 only for states; b contains h),
//   - its quadrature weights q_p:  ∫ L dt ≈ Σ_i Σ_p q_p L(z_{k_p}).
// The NLP (x: every grid point's z, see nlp_layout.hpp):
//   J(x)   = Σ_c w_c Σ_k Q_k L_c(z_k; k, t_k)       Q_k = Σ of q_p over intervals sharing k
//            + Σ_e w_e E_e(z_0, z_N)                 (endpoint costs, CostTerm::endpoint)
//   g(x)   = [ path g_c(z_k) at its grid points | stencils per interval | endpoint V(z_0, z_N) ]
//   bounds = VariableInfo bounds (initial / final bounds at grid 0 / G−1)
//   ∇²L    = σ Σ_c w_c Σ_k Q_k ∇²L_c + Σ_{path rows} λ ∇²g + Σ_k Σ_j μ_kj ∇²f_j(z_k)
//            + Σ λ_e ∇²V_e,  with μ_kj = Σ over stencil rows r using f_j at k of λ_r b_p.
// Jacobian and Hessian structures are computed once (duplicates merged through precomputed
// scatter maps); values per call write into caller buffers through a Workspace, no allocation.
// The grid points are evaluated on TranscriptionOptions::threads workers (a WorkerPool started
// once): every function evaluation writes only its own slot of the Workspace, and the sums
// over slots (objective, scatter into the NLP's vectors) run afterwards on the caller in a
// fixed order, so every thread count gives the same bits (tests/transcription,
// tests/solve/hanging_mass_threads_test.cpp).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/worker_pool.hpp"
#include "ocp/ocp_problem.hpp"
#include "transcription/mesh.hpp"
#include "transcription/nlp_layout.hpp"

namespace musco {

struct IntervalStencil {
  StencilInfo info;
  std::vector<double> variable;  // a_p, P + 1 entries
  std::vector<double> dynamics;  // b_p, P + 1 entries (empty: no dynamics term)
  /// The Hermite interpolation rows that take the problem's MidpointCorrection (minus its value
  /// at the interval's midpoint, local point 1).
  bool takesMidpointCorrection = false;
};

IntervalStencil stencil(const std::string& name, VariableKind kind, std::vector<double> variable,
                        std::vector<double> dynamics);

/// What a scheme supplies to the base.
struct SchemeDefinition {
  int pointsPerInterval = 1;
  std::vector<IntervalStencil> stencils;
  std::vector<double> quadrature;  // q_p, P + 1 entries
};

class Transcription {
 public:
  /// Per-thread evaluation buffers; create with createWorkspace().
  struct Workspace {
    std::vector<double> endpointZ, dynamicsValues, jacobianSource, costValues, gradientSource,
        hessianSource, hessianWeights, correctionValues, correctionWeights;
  };

  virtual ~Transcription() = default;
  Transcription(const Transcription&) = delete;
  Transcription& operator=(const Transcription&) = delete;

  const OcpProblem& getProblem() const { return problem_; }
  const Mesh& getMesh() const { return mesh_; }
  const NlpLayout& getLayout() const { return layout_; }
  Scheme getScheme() const { return scheme_; }
  /// The grid times of the problem's (guess) window; with a free final time the solution's are
  /// calcGridTimes(x).
  const std::vector<double>& gridTimes() const { return times_; }
  /// t_k at an NLP point: gridTimes() stretched to the final time in x when it is free.
  std::vector<double> calcGridTimes(const double* x) const;
  /// Q_k of every grid point.
  const std::vector<double>& quadratureWeights() const { return quadrature_; }
  int numVariables() const { return layout_.numVariables(); }
  int numConstraints() const { return layout_.numConstraints(); }
  /// The worker threads evaluating the grid points.
  int numThreads() const { return pool_->numWorkers(); }

  Workspace createWorkspace() const;

  void getVariableBounds(double* lower, double* upper) const;
  void getConstraintBounds(double* lower, double* upper) const;
  /// Every grid point at its VariableInfo::guess.
  Eigen::VectorXd initialGuess() const;
  /// x from a trajectory Z (G × n_z, row k = z_k), and back.
  Eigen::VectorXd packTrajectory(const Eigen::MatrixXd& trajectory) const;
  Eigen::MatrixXd unpackTrajectory(const double* x) const;

  double calcObjective(Workspace& ws, const double* x) const;
  /// terms: one per cost, w_c Σ_k Q_k L_c(z_k) (the objective's breakdown).
  void calcObjectiveTerms(Workspace& ws, const double* x, double* terms) const;
  void calcGradient(Workspace& ws, const double* x, double* gradient) const;
  void calcConstraints(Workspace& ws, const double* x, double* g) const;

  int numJacobianNonzeros() const { return static_cast<int>(jacobianRows_.size()); }
  const std::vector<int>& getJacobianRows() const { return jacobianRows_; }
  const std::vector<int>& getJacobianCols() const { return jacobianCols_; }
  void calcJacobian(Workspace& ws, const double* x, double* values) const;

  /// Lower triangle (row >= col) of the Hessian of the Lagrangian.
  int numHessianNonzeros() const { return static_cast<int>(hessianRows_.size()); }
  const std::vector<int>& getHessianRows() const { return hessianRows_; }
  const std::vector<int>& getHessianCols() const { return hessianCols_; }
  void calcHessian(Workspace& ws, const double* x, double objectiveFactor, const double* lambda,
                   double* values) const;

 protected:
  Transcription(const OcpProblem& problem, const TranscriptionOptions& options,
                SchemeDefinition scheme);

 private:
  enum class SlotKind { Dynamics, Path, Cost, Endpoint, Correction };
  struct Slot {  // one function evaluated at one grid point (or at the endpoints)
    SlotKind kind;
    const OcpFunction* function;
    int index;  // path / cost / endpoint number
    int grid;   // −1: endpoint
    int row;    // first constraint row (path, endpoint; correction: its interval's Hermite rows)
    int correction = -1;  // correction: its block in Workspace::correctionValues / Weights
    int jacobianOffset = -1, hessianOffset = -1;
    double costScale = 0;  // w_c Q_k
  };
  struct Scatter {
    int source, destination;
    double scale;
  };
  struct LinearTerm {
    int row, source;
    double coefficient;
  };

  PointContext context(const Slot& slot) const;
  /// z of a slot; the endpoint slots read ws.endpointZ, filled by prepareEndpoints.
  const double* pointOf(const Workspace& ws, const Slot& slot, const double* x) const;
  void prepareEndpoints(Workspace& ws, const double* x) const;
  /// Runs evaluate(slot) for every slot of `kind`s, grid point by grid point on the workers.
  template <class Evaluate>
  void forEachSlot(Evaluate&& evaluate) const;
  int globalVariable(const Slot& slot, int local) const;
  void buildSlots();
  void buildJacobian();
  void buildHessian();

  const OcpProblem& problem_;
  const OcpFunction* dynamics_ = nullptr;          // the problem's, or its time-scaled form
  std::vector<const OcpFunction*> costFunctions_;  // likewise, per cost
  std::vector<std::shared_ptr<const OcpFunction>> owned_;
  Scheme scheme_;
  Mesh mesh_;
  SchemeDefinition definition_;
  NlpLayout layout_;
  std::vector<double> times_, quadrature_;
  std::vector<Slot> slots_;
  std::vector<int> itemBegin_;  // slots_[itemBegin_[i] .. itemBegin_[i+1]) share a grid point
  std::unique_ptr<WorkerPool> pool_;
  int jacobianSourceSize_ = 0, hessianSourceSize_ = 0, gradientSourceSize_ = 0;
  std::vector<LinearTerm> stencilVariableTerms_, stencilDynamicsTerms_;
  std::vector<int> jacobianRows_, jacobianCols_, hessianRows_, hessianCols_;
  std::vector<double> jacobianBase_;  // constant stencil coefficients, merged
  std::vector<int> stencilRows_;
  std::vector<Scatter> jacobianScatter_, gradientScatter_, hessianScatter_, dynamicsWeights_;
};

/// The default of TranscriptionOptions::threads: the hardware threads, at most 8 (beyond that
/// MUMPS, which is sequential, dominates an iteration).
int defaultTranscriptionThreads();

/// Trapezoidal or HermiteSimpson per options.scheme.
std::unique_ptr<Transcription> createTranscription(const OcpProblem& problem,
                                                   const TranscriptionOptions& options);

}  // namespace musco
