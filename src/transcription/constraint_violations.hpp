#pragma once
// Which constraints an iterate violates, grouped by what they are (one group per path row
// kind or defect of one state), for the message of a failed solve: users need to know that,
// say, the tendon-force defect of one muscle over 0.97–1.07 s is what Ipopt could not meet.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "transcription/transcription.hpp"

namespace musco {

struct ConstraintViolation {
  std::string what;       ///< NlpLayout::ConstraintRow::what
  double worst = 0;       ///< largest distance outside its bounds (the constraint's units)
  int rows = 0;           ///< rows of the group outside their bounds by more than the tolerance
  double t0 = 0, t1 = 0;  ///< time span of those rows (a defect spans its interval)
};

/// Groups whose rows leave their bounds by more than `tolerance` at x, worst group first, at
/// most `maxGroups`.
std::vector<ConstraintViolation> findConstraintViolations(const Transcription& transcription,
                                                          const Eigen::VectorXd& x,
                                                          double tolerance, int maxGroups);

}  // namespace musco
