#include "report/html_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "common/error.hpp"

namespace musco {
namespace {

using Json = nlohmann::ordered_json;

/// HTML text and attribute values escape as SVG's do (verify/svg_plot.hpp).
std::string escapeHtml(const std::string& text) { return escapeXml(text); }

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

/// The figure's SVG without its XML prolog, its ids made unique in the page.
std::string inlineSvg(const PlotFigure& figure, int index) {
  std::string svg = renderSvg(figure);
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
  replaceAll(svg, "plot-area", fmt::format("plot-area-{}", index));
  replaceAll(svg, "id=\"marker-", fmt::format("id=\"marker-{}-", index));
  replaceAll(svg, "url(#marker-", fmt::format("url(#marker-{}-", index));
  return svg;
}

std::string cell(const Json& v) {
  if (v.is_number_float()) return fmt::format("{:.4g}", v.get<double>());
  if (v.is_string()) return escapeHtml(v.get<std::string>());
  if (v.is_null()) return "–";
  return escapeHtml(v.dump());
}

/// {row: {column: value}} as a table, rows in order, the columns of the first row.
std::string objectTable(const Json& rows, const std::string& rowHeader) {
  if (!rows.is_object() || rows.empty()) return "";
  std::vector<std::string> columns;
  for (const auto& [key, value] : rows.begin().value().items()) columns.push_back(key);
  std::string html = "<table><tr><th>" + escapeHtml(rowHeader) + "</th>";
  for (const std::string& c : columns) html += "<th>" + escapeHtml(c) + "</th>";
  html += "</tr>\n";
  for (const auto& [name, row] : rows.items()) {
    html += "<tr><td>" + escapeHtml(name) + "</td>";
    for (const std::string& c : columns)
      html += "<td>" + (row.contains(c) ? cell(row[c]) : std::string("–")) + "</td>";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

/// {name: value} objects side by side as columns of one table: {"solution": {c: v}, ...}.
std::string columnsTable(const Json& j, const std::vector<std::string>& keys,
                         const std::string& rowHeader) {
  Json rows = Json::object();
  for (const std::string& k : keys)
    if (j.contains(k) && j[k].is_object())
      for (const auto& [name, value] : j[k].items()) rows[name][k] = value;
  return objectTable(rows, rowHeader);
}

std::string summarySection(const Table& s, const std::string& runOptions) {
  std::string html = "<section id=\"summary\"><h2>Summary</h2>\n<table>\n";
  const auto row = [&](const std::string& k, const std::string& v) {
    html += "<tr><th>" + escapeHtml(k) + "</th><td>" + escapeHtml(v) + "</td></tr>\n";
  };
  row("solution", s.sourceFile);
  if (!s.name.empty()) row("name", s.name);
  row("time",
      fmt::format("{:.6g} – {:.6g} s, {} rows", s.time.front(), s.time.back(), s.numRows()));
  row("columns", std::to_string(s.numColumns()));
  for (const auto& [key, value] : s.metadata)
    if (key != "DataType" && key != "version" && key != "OpenSimVersion")
      row(key + (key == "solver_duration" ? " (s)" : ""), value);
  html += "</table>\n";
  if (!runOptions.empty())
    html +=
        "<h3>Run options (the model, data files and every option, as a setup file that "
        "reruns it when saved beside this page)</h3>\n<pre class=\"run-options\">" +
        escapeHtml(runOptions) + "</pre>\n";
  return html + "</section>\n";
}

std::string verifySection(const std::string& path, const Json& v) {
  std::string html = "<section id=\"verification\"><h2>Verification</h2>\n";
  html += "<p>Report: " + escapeHtml(path) + ". Verdict: <strong>" +
          (v.value("pass", false) ? "pass" : "FAIL") + "</strong></p>\n";
  if (v.contains("failures") && v["failures"].is_array() && !v["failures"].empty()) {
    html += "<ul>\n";
    for (const Json& f : v["failures"]) html += "<li>" + cell(f) + "</li>\n";
    html += "</ul>\n";
  }
  if (v.contains("thresholds")) {
    html += "<h3>Thresholds</h3>\n";
    Json rows = Json::object();
    for (const auto& [name, value] : v["thresholds"].items()) rows[name] = Json{{"value", value}};
    html += objectTable(rows, "threshold");
  }
  Json overall = Json::object();
  for (const char* k : {"cvodes", "idas", "cvodes_idas_difference"})
    if (v.contains(k) && v[k].contains("overall")) overall[k] = v[k]["overall"];
  if (!overall.empty()) {
    html += "<h3>Muscle replay errors (activation and normalised tendon force, –)</h3>\n";
    html += objectTable(overall, "integrator");
    if (v["cvodes"].contains("muscles")) {
      html += "<h4>Per muscle (CVODES)</h4>\n" + objectTable(v["cvodes"]["muscles"], "muscle");
    }
  }
  if (v.contains("joint_moment_rms"))
    html += "<h3>Joint-moment RMS error against the net moments (N·m or N)</h3>\n" +
            columnsTable(v["joint_moment_rms"], {"net_rms", "solution", "cvodes", "idas"},
                         "coordinate");
  if (v.contains("forward") && v["forward"].is_object()) {
    const Json& f = v["forward"];
    html += "<h3>Forward simulation</h3>\n<p>reached " + cell(f.value("reached_time", Json())) +
            " s" +
            (f.contains("stopped") && !f["stopped"].is_null() ? "; stopped: " + cell(f["stopped"])
                                                              : "") +
            (f.contains("failure") && !f["failure"].is_null() ? "; failure: " + cell(f["failure"])
                                                              : "") +
            "</p>\n";
    html +=
        "<h4>Drift from the reference (rad or m; rad/s or m/s)</h4>\n" +
        columnsTable(f, {"drift_max", "drift_rms", "drift_end", "drift_time_exceeding_threshold"},
                     "state");
  }
  return html + "</section>\n";
}

const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1200px; padding: 0 1em; color: #111; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #999; margin-top: 1.5em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: left; }
td { font-variant-numeric: tabular-nums; }
.grid { display: grid; grid-template-columns: repeat(2, minmax(0, 1fr)); gap: 0.5em 1em; }
figure.plot { margin: 0; } figure.plot svg { width: 100%; height: auto; display: block; }
figure.wide { grid-column: 1 / span 2; }
pre.run-options { font-size: 0.8em; background: #f4f4f4; padding: 0.6em; overflow-x: auto; }
)";

}  // namespace

std::string renderHtmlReport(const Table& solution, const std::vector<ReportFigure>& figures,
                             const std::string& verifyPath, const std::string& verifyJson,
                             const std::string& runOptions) {
  Json verify;
  if (!verifyJson.empty()) {
    try {
      verify = Json::parse(verifyJson);
    } catch (const Json::parse_error& e) {
      throw InputError(verifyPath, 0, std::string("not a JSON verification report: ") + e.what());
    }
    if (!verify.is_object() || !verify.contains("pass"))
      throw InputError(verifyPath, 0,
                       "not a verification report of musco verify (no \"pass\" member)");
  }
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<title>musco report: " + escapeHtml(solution.sourceFile) + "</title>\n";
  html += std::string("<style>") + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>musco report: " + escapeHtml(solution.sourceFile) + "</h1>\n";
  html += summarySection(solution, runOptions);

  const struct {
    const char* id;
    const char* title;
  } sections[] = {
      {"activations",
       "Activations (solid) and excitations (dashed); EMG, where given, as circles scaled to the "
       "activation's peak"},
      {"tendon-forces", "Normalised tendon forces"},
      {"fiber-lengths", "Normalised fiber lengths"},
      {"coordinates", "Coordinates"},
      {"actuators", "Actuator controls (reserves, residuals and other actuators)"},
      {"moments",
       "Net generalized forces (solid black), the actuators' share (dashed) and the muscles' "
       "(solid blue)"},
      {"residuals", "Force-balance residuals"},
      {"actuator-forces", "Actuator forces"},
      {"tracking-errors", "Tracking errors (musco track)"},
      {"convergence", "Ipopt's convergence"}};
  int index = 0;
  for (const auto& section : sections) {
    std::string body;
    int column = 0;  // of the two-column grid, where the next figure lands
    for (size_t i = 0; i < figures.size(); ++i) {
      const ReportFigure& f = figures[i];
      if (f.section != section.id) continue;
      const bool wide = f.pairKey.empty();
      const bool pairStarts = i + 1 < figures.size() && figures[i + 1].section == f.section &&
                              figures[i + 1].pairKey == f.pairKey && !wide;
      // A right/left pair starts a row of its own.
      if ((wide || pairStarts) && column == 1) {
        body += "<div></div>\n";
        column = 0;
      }
      body += fmt::format("<figure class=\"plot{}\" id=\"figure-{}\">\n{}</figure>\n",
                          wide ? " wide" : "", index, inlineSvg(f.figure, index));
      ++index;
      column = wide ? 0 : 1 - column;
    }
    if (!body.empty())
      html += fmt::format(
          "<section id=\"{}\"><h2>{}</h2>\n<div class=\"grid\">\n{}</div>\n</section>\n",
          section.id, section.title, body);
  }
  if (!verifyJson.empty()) html += verifySection(verifyPath, verify);
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace musco
