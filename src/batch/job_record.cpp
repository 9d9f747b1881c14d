#include "batch/job_record.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"

namespace musco::batch {
namespace {

using Json = nlohmann::ordered_json;

const std::vector<std::string> kColumns = {
    "job",         "command",     "status",         "exit_code",       "objective",
    "iterations",  "wall_time_s", "worst_residual", "largest_reserve", "verify",
    "peak_rss_mb", "outputs",     "message"};

std::string quote(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ";") + s;
  return out;
}

/// The fields of one CSV record starting at `at` (which moves past it); quoted fields may span
/// lines.
std::vector<std::string> parseRecord(const std::string& text, size_t& at) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (; at < text.size(); ++at) {
    const char c = text[at];
    if (quoted) {
      if (c == '"' && at + 1 < text.size() && text[at + 1] == '"') {
        fields.back() += '"';
        ++at;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      ++at;
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

bool succeeded(const JobRecord& r) { return r.status == "done" || r.status == "up-to-date"; }

std::string toStampJson(const JobRecord& r) {
  Json j;
  j["job"] = r.name;
  j["command"] = r.command;
  j["hash"] = r.hash;
  j["exit_code"] = r.exitCode;
  j["wall_time_s"] = r.wallSeconds;
  j["peak_rss_kb"] = r.peakRssKb;
  if (r.objective) j["objective"] = *r.objective;
  if (r.iterations) j["iterations"] = *r.iterations;
  if (r.worstResidual) j["worst_residual"] = *r.worstResidual;
  if (r.largestReserve) j["largest_reserve"] = *r.largestReserve;
  j["verify"] = r.verify;
  j["outputs"] = r.outputs;
  return j.dump(2) + "\n";
}

std::optional<JobRecord> readStamp(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const Json j = Json::parse(in);
    JobRecord r;
    r.name = j.at("job").get<std::string>();
    r.command = j.at("command").get<std::string>();
    r.hash = j.at("hash").get<std::string>();
    r.exitCode = j.at("exit_code").get<int>();
    r.wallSeconds = j.at("wall_time_s").get<double>();
    r.peakRssKb = j.at("peak_rss_kb").get<long>();
    if (j.contains("objective")) r.objective = j["objective"].get<double>();
    if (j.contains("iterations")) r.iterations = j["iterations"].get<long>();
    if (j.contains("worst_residual")) r.worstResidual = j["worst_residual"].get<double>();
    if (j.contains("largest_reserve")) r.largestReserve = j["largest_reserve"].get<double>();
    r.verify = j.at("verify").get<std::string>();
    r.outputs = j.at("outputs").get<std::vector<std::string>>();
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged stamp: the job runs again
  }
}

std::string formatSummaryCsv(const std::vector<JobRecord>& records) {
  std::string text;
  for (const std::string& c : kColumns) text += (text.empty() ? "" : ",") + c;
  text += "\n";
  for (const JobRecord& r : records) {
    const std::vector<std::string> fields = {
        r.name,
        r.command,
        r.status,
        r.exitCode >= 0 ? std::to_string(r.exitCode) : "",
        number(r.objective),
        r.iterations ? std::to_string(*r.iterations) : "",
        r.status == "blocked" || r.status == "missing" ? "" : fmt::format("{:.3f}", r.wallSeconds),
        number(r.worstResidual),
        number(r.largestReserve),
        r.verify,
        r.peakRssKb > 0 ? fmt::format("{:.1f}", r.peakRssKb / 1024.0) : "",
        joined(r.outputs),
        r.message};
    std::string line;
    for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + quote(fields[i]);
    text += line + "\n";
  }
  return text;
}

std::vector<JobRecord> readSummaryCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "summary not found");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  size_t at = 0;
  int line = 1;
  if (parseRecord(text, at) != kColumns)
    throw InputError(path, 1, "not a batch summary (expected the header " + joined(kColumns) + ")");
  std::vector<JobRecord> records;
  while (at < text.size()) {
    ++line;
    const std::vector<std::string> f = parseRecord(text, at);
    if (f.size() == 1 && f[0].empty()) continue;
    if (f.size() != kColumns.size())
      throw InputError(path, line,
                       fmt::format("{} fields, expected {}", f.size(), kColumns.size()));
    try {
      JobRecord r;
      r.name = f[0];
      r.command = f[1];
      r.status = f[2];
      r.exitCode = f[3].empty() ? -1 : std::stoi(f[3]);
      if (!f[4].empty()) r.objective = std::stod(f[4]);
      if (!f[5].empty()) r.iterations = std::stol(f[5]);
      r.wallSeconds = f[6].empty() ? 0 : std::stod(f[6]);
      if (!f[7].empty()) r.worstResidual = std::stod(f[7]);
      if (!f[8].empty()) r.largestReserve = std::stod(f[8]);
      r.verify = f[9];
      r.peakRssKb = f[10].empty() ? 0 : static_cast<long>(std::stod(f[10]) * 1024.0 + 0.5);
      for (size_t start = 0; start < f[11].size();) {
        const size_t end = std::min(f[11].find(';', start), f[11].size());
        r.outputs.push_back(f[11].substr(start, end - start));
        start = end + 1;
      }
      r.message = f[12];
      records.push_back(std::move(r));
    } catch (const std::logic_error&) {
      throw InputError(path, line, "a number field does not read as a number");
    }
  }
  return records;
}

}  // namespace musco::batch
