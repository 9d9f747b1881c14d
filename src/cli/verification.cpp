#include "cli/verification.hpp"

#include <fmt/format.h>

#include "cli/command_registry.hpp"
#include "common/log.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "io/atomic_file.hpp"
#include "verify/verify_report.hpp"

namespace musco::cli {

int runVerification(const InverseCase& c, const Eigen::MatrixXd& trajectory,
                    const std::string& jsonPath) {
  progress("verifying: CVODES and IDAS replay of {} muscles", c.problem->getMuscles().size());
  const VerifyReport report = verifySolution(*c.problem, trajectory, c.transcriptionOptions);
  writeFileAtomically(jsonPath, toJson(report) + "\n");
  fmt::print("{}", formatSummary(report));
  fmt::print("verification: {} (report: {})\n", report.pass ? "pass" : "FAIL", jsonPath);
  if (report.pass) return kSuccess;
  for (const std::string& failure : report.failures) fmt::print(stderr, "error: {}\n", failure);
  return kFailed;
}

}  // namespace musco::cli
