#include "batch/job_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "io/table.hpp"
#include "io/table_reader.hpp"

namespace musco::batch {
namespace {

namespace fs = std::filesystem;

std::optional<Table> tryReadTable(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    return readTable(path);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// The largest |value| over the columns whose label ends with `suffix` (none: nullopt).
std::optional<double> largestOf(const Table& t, const std::string& suffix) {
  std::optional<double> largest;
  for (Eigen::Index c = 0; c < t.numColumns(); ++c) {
    const std::string& label = t.labels[c];
    if (label.size() < suffix.size() ||
        label.compare(label.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const double v = t.numRows() ? t.data.col(c).cwiseAbs().maxCoeff() : 0.0;
    largest = largest ? std::max(*largest, v) : v;
  }
  return largest;
}

std::string verdictOf(const std::string& path) {
  std::ifstream in(path);
  if (path.empty() || !in) return "";
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("pass") && j["pass"].is_boolean())
      return j["pass"].get<bool>() ? "pass" : "fail";
  } catch (const std::exception&) {
  }
  return "";
}

}  // namespace

void readJobMetrics(const Job& job, const std::string& folder, JobRecord& record) {
  if (job.command == "inverse" || job.command == "track" || job.command == "solve")
    if (const auto solution = tryReadTable(outputPath(job, "output", folder))) {
      try {
        if (auto v = solution->metadataValue("objective")) record.objective = std::stod(*v);
        if (auto v = solution->metadataValue("num_iterations")) record.iterations = std::stol(*v);
      } catch (const std::logic_error&) {
      }
    }
  if (const auto outputs = tryReadTable(outputPath(job, "outputs", folder))) {
    record.worstResidual = largestOf(*outputs, "|force_balance_residual");
    record.largestReserve = largestOf(*outputs, "|actuation");
  }
  if (job.command == "verify")
    record.verify = verdictOf(outputPath(job, "output", folder));
  else if (job.command == "inverse" || job.command == "track")
    record.verify = verdictOf(outputPath(job, "verify", folder));

  // Every file the job left in its folder, in a stable order.
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(folder, ec))
    if (e.is_regular_file(ec)) files.push_back(fs::relative(e.path(), folder, ec).string());
  std::sort(files.begin(), files.end());
  record.outputs = files;
}

}  // namespace musco::batch
