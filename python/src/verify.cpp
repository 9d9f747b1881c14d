// musco.verify: the forward replay of an inverse solution (verify/verify_report.hpp), as
// `musco verify` and `musco inverse --verify` run it, the GIL released. The JSON text is the
// report file the command line writes; the replayed muscle states come back as arrays.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "inverse/solution_tables.hpp"
#include "prepared_case.hpp"
#include "table_conversion.hpp"
#include "verify/verify_report.hpp"

namespace py = pybind11;

namespace musco::python {

void bindVerify(py::module_& m) {
  m.def(
      "verify_inverse",
      [](const std::shared_ptr<PreparedCase>& prepared, const py::dict& solutionTable) {
        const Table table = tableFromDict(solutionTable);
        VerifyReport report;
        {
          py::gil_scoped_release release;
          const InverseCase& c = *prepared->c;
          const Eigen::MatrixXd trajectory = readSolutionTrajectory(c, table);
          report = verifySolution(*c.problem, trajectory, c.transcriptionOptions);
        }
        py::dict d;
        d["json"] = toJson(report) + "\n";
        d["summary"] = formatSummary(report);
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
      py::arg("case"), py::arg("solution_table"),
      "Replays a solution table of this case with CVODES and IDAS (musco verify).");
}

}  // namespace musco::python
