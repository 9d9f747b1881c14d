#pragma once
// The summary's figures of a job, read from the files its command already writes: objective
// and iterations from a solution's Moco header (`objective`, `num_iterations`), the worst
// force-balance residual and the largest reserve from inverse's outputs table (the largest
// |…|force_balance_residual| and |…|actuation| over every grid point), and the verdict from a
// verification report's `pass` (verify, or inverse/track with --verify). A figure whose file is
// missing or unreadable stays empty: a failed job may have written only some of them.
#include <string>

#include "batch/job.hpp"
#include "batch/job_record.hpp"

namespace musco::batch {

/// Fills `record`'s figures and output list from the job's outputs in `folder`.
void readJobMetrics(const Job& job, const std::string& folder, JobRecord& record);

}  // namespace musco::batch
