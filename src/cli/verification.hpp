#pragma once
// Verification of an inverse solution by forward integration (verify/), as `musco verify` and
// `musco inverse --verify` run it: replay, summary on stdout, JSON report written atomically.
#include <Eigen/Core>
#include <string>

namespace musco {
struct InverseCase;
}

namespace musco::cli {

/// Returns kSuccess when the verdict passes, kFailed (with the failures on stderr) otherwise.
int runVerification(const InverseCase& inverseCase, const Eigen::MatrixXd& trajectory,
                    const std::string& jsonPath);

}  // namespace musco::cli
