#include "transcription/trapezoidal.hpp"

namespace musco {

namespace {
TranscriptionOptions trapezoidalOptions(TranscriptionOptions options) {
  options.scheme = Scheme::Trapezoidal;
  return options;
}
}  // namespace

SchemeDefinition Trapezoidal::definition(double h, bool parameters) {
  SchemeDefinition scheme;
  scheme.pointsPerInterval = 1;
  scheme.stencils.push_back(
      stencil("trapezoidal defect", VariableKind::State, {-1.0, 1.0}, {-0.5 * h, -0.5 * h}));
  if (parameters)
    scheme.stencils.push_back(
        stencil("parameter continuity", VariableKind::Parameter, {-1.0, 1.0}, {}));
  scheme.quadrature = {0.5 * h, 0.5 * h};
  return scheme;
}

Trapezoidal::Trapezoidal(const OcpProblem& problem, const TranscriptionOptions& options)
    : Transcription(problem, trapezoidalOptions(options),
                    definition(Mesh::create(trapezoidalOptions(options), problem.getInitialTime(),
                                            problem.getFinalTime())
                                   .intervalLength(),
                               problem.numParameters() > 0)) {}

}  // namespace musco
