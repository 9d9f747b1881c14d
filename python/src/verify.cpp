// musco.verify: the forward replay of an inverse solution (verify/verify_report.hpp), as
// `musco verify` and `musco inverse --verify` run it, the GIL released. The JSON text is the
// report file the command line writes; the replayed muscle states come back as arrays.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.hpp"
#include "common/error.hpp"
#include "drift_report.hpp"
#include "inverse/solution_tables.hpp"
#include "prepared_case.hpp"
#include "table_conversion.hpp"
#include "verify/forward_simulation.hpp"
#include "verify/inverse_forward_problem.hpp"
#include "verify/verify_report.hpp"

namespace py = pybind11;

namespace musco::python {

void bindVerify(py::module_& m) {
  m.def(
      "verify_inverse",
      [](const std::shared_ptr<PreparedCase>& prepared, const py::dict& solutionTable, bool forward,
         std::optional<std::pair<double, double>> trackGains) {
        const Table table = tableFromDict(solutionTable);
        VerifyReport report;
        std::string json, summary, forwardFailure;
        {
          py::gil_scoped_release release;
          const InverseCase& c = *prepared->c;
          const Eigen::MatrixXd trajectory = readSolutionTrajectory(c, table);
          report = verifySolution(*c.problem, trajectory, c.transcriptionOptions);
          json = toJson(report);
          summary = formatSummary(report);
          // As cli/verification.cpp: --forward, or --track-gains KP,KD (which implies it).
          if (forward || trackGains) {
            const ForwardOptions options = forwardOptionsOf(trackGains);
            const ForwardReport fr =
                simulateForward(makeInverseForwardProblem(c, trajectory), options);
            json = addForwardJson(json, fr);
            summary += formatSummary(fr);
            if (!fr.succeeded()) forwardFailure = fr.failure;
          }
        }
        py::dict d;
        d["json"] = json + "\n";
        d["summary"] = summary;
        d["forward_failure"] = forwardFailure;
        d["pass"] = report.pass;
        d["failures"] = report.failures;
        d["times"] = report.times;
        d["muscles"] = report.muscleNames;
        d["solution_activation"] = report.solution.activation;
        d["solution_tendon_force"] = report.solution.normTendonForce;
        d["cvodes_activation"] = report.cvodes.states.activation;
        d["cvodes_tendon_force"] = report.cvodes.states.normTendonForce;
        d["idas_activation"] = report.idas.states.activation;
        d["idas_tendon_force"] = report.idas.states.normTendonForce;
        return d;
      },
      py::arg("case"), py::arg("solution_table"), py::arg("forward") = false,
      py::arg("track_gains") = py::none(),
      "Replays a solution table of this case with CVODES and IDAS (musco verify); with "
      "`forward` (or `track_gains` (KP, KD)) also the multibody forward simulation "
      "(--forward, --track-gains).");
}

}  // namespace musco::python
