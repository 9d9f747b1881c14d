#include "transcription/hermite_simpson.hpp"

namespace musco {

namespace {
TranscriptionOptions hermiteSimpsonOptions(TranscriptionOptions options) {
  options.scheme = Scheme::HermiteSimpson;
  return options;
}
}  // namespace

SchemeDefinition HermiteSimpson::definition(double h, bool interpolateMidpointControls,
                                            bool parameters) {
  SchemeDefinition scheme;
  scheme.pointsPerInterval = 2;
  scheme.stencils.push_back(
      stencil("hermite defect", VariableKind::State, {-0.5, 1.0, -0.5}, {-h / 8, 0.0, h / 8}));
  scheme.stencils.back().takesMidpointCorrection = true;
  scheme.stencils.push_back(stencil("simpson defect", VariableKind::State, {-1.0, 0.0, 1.0},
                                    {-h / 6, -4 * h / 6, -h / 6}));
  if (interpolateMidpointControls)
    scheme.stencils.push_back(
        stencil("control interpolation", VariableKind::Control, {-0.5, 1.0, -0.5}, {}));
  if (parameters) {
    scheme.stencils.push_back(
        stencil("parameter continuity to midpoint", VariableKind::Parameter, {-1.0, 1.0, 0.0}, {}));
    scheme.stencils.push_back(
        stencil("parameter continuity", VariableKind::Parameter, {0.0, -1.0, 1.0}, {}));
  }
  scheme.quadrature = {h / 6, 4 * h / 6, h / 6};
  return scheme;
}

HermiteSimpson::HermiteSimpson(const OcpProblem& problem, const TranscriptionOptions& options)
    : Transcription(problem, hermiteSimpsonOptions(options),
                    definition(Mesh::create(hermiteSimpsonOptions(options),
                                            problem.getInitialTime(), problem.getFinalTime())
                                   .intervalLength(),
                               options.interpolateMidpointControls, problem.numParameters() > 0)) {}

}  // namespace musco
