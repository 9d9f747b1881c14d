#include "verify/verify_plots.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <limits>

#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "verify/forward_simulation.hpp"
#include "verify/verify_report.hpp"

namespace musco {
namespace {

constexpr double kRadToDeg = 57.29577951308232;
constexpr double kMToCm = 100;

std::vector<double> column(const Eigen::MatrixXd& matrix, size_t m) {
  std::vector<double> values(static_cast<size_t>(matrix.rows()));
  for (Eigen::Index k = 0; k < matrix.rows(); ++k)
    values[static_cast<size_t>(k)] = matrix(k, static_cast<Eigen::Index>(m));
  return values;
}

bool hasColumn(const Eigen::MatrixXd& matrix, size_t m, size_t rows) {
  return static_cast<size_t>(matrix.rows()) == rows && static_cast<Eigen::Index>(m) < matrix.cols();
}

/// Solution (markers), CVODES and IDAS (lines) of one state column.
PlotFigure makeStateFigure(const VerifyReport& r, size_t m, const Eigen::MatrixXd& solution,
                           const Eigen::MatrixXd& cvodes, const Eigen::MatrixXd& idas,
                           const std::string& quantity, const std::string& yLabel) {
  if (m >= r.muscleNames.size())
    throw Error(
        fmt::format("plot: muscle index {} out of range ({} muscles)", m, r.muscleNames.size()));
  PlotFigure f;
  f.title = fmt::format("{}: {}", r.muscleNames[m], quantity);
  f.xLabel = "time (s)";
  f.yLabel = yLabel;
  const size_t rows = r.times.size();
  if (hasColumn(solution, m, rows))
    f.series.push_back({"solution (grid points)", r.times, column(solution, m),
                        PlotSeries::Style::Markers, "#000000", false});
  if (r.ranCvodes && hasColumn(cvodes, m, rows))
    f.series.push_back({"CVODES replay (explicit)", r.times, column(cvodes, m),
                        PlotSeries::Style::Line, "#1f77b4", false});
  if (r.ranIdas && hasColumn(idas, m, rows))
    f.series.push_back({"IDAS replay (implicit)", r.times, column(idas, m), PlotSeries::Style::Line,
                        "#d62728", true});
  return f;
}

}  // namespace

void createPlotDirectory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(fmt::format("--plots {}: not a folder (a file of that name exists)", dir));
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(fmt::format("--plots {}: cannot create the folder: {}", dir, ec.message()));
}

std::string toPlotFileStem(const std::string& name) {
  std::string stem = name;
  for (char& c : stem) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return stem;
}

PlotFigure makeActivationFigure(const VerifyReport& r, size_t m) {
  return makeStateFigure(r, m, r.solution.activation, r.cvodes.states.activation,
                         r.idas.states.activation, "activation", "activation a");
}

PlotFigure makeTendonForceFigure(const VerifyReport& r, size_t m) {
  return makeStateFigure(r, m, r.solution.normTendonForce, r.cvodes.states.normTendonForce,
                         r.idas.states.normTendonForce, "normalized tendon force",
                         "normalized tendon force F_T / F_max");
}

PlotFigure makeDriftFigure(const ForwardReport& fr) {
  PlotFigure f;
  f.title = "forward simulation: drift from the reference kinematics";
  if (!fr.stopped.empty()) f.title += " (stopped: the model fell)";
  f.xLabel = "time (s)";
  f.yLabel = "q − q_ref (° rotational, cm translational)";
  const size_t rows = fr.times.size();
  for (size_t e = 0; e < fr.coordinateNames.size(); ++e) {
    const bool rotational = e < fr.rotational.size() ? fr.rotational[e] : true;
    std::vector<double> y(rows, std::numeric_limits<double>::quiet_NaN());
    if (static_cast<size_t>(fr.drift.rows()) == rows &&
        static_cast<Eigen::Index>(e) < fr.drift.cols())
      for (size_t k = 0; k < rows; ++k)
        y[k] = fr.drift(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(e)) *
               (rotational ? kRadToDeg : kMToCm);
    f.series.push_back({fmt::format("{} ({})", fr.coordinateNames[e], rotational ? "°" : "cm"),
                        fr.times, std::move(y), PlotSeries::Style::Line, "", false});
  }
  if (!fr.times.empty()) {
    const std::vector<double> ends{fr.times.front(), fr.times.back()};
    f.series.push_back(
        {"threshold +1° / +1 cm", ends, {1.0, 1.0}, PlotSeries::Style::Line, "#000000", true});
    f.series.push_back(
        {"threshold −1° / −1 cm", ends, {-1.0, -1.0}, PlotSeries::Style::Line, "#000000", true});
  }
  return f;
}

std::vector<std::string> writeVerifyPlots(const std::string& dir, const VerifyReport& report,
                                          const ForwardReport* forward) {
  createPlotDirectory(dir);
  const std::filesystem::path folder(dir);
  std::vector<std::string> written;
  const auto write = [&](const std::string& name, const PlotFigure& figure) {
    const std::string path = (folder / name).string();
    writeFileAtomically(path, renderSvg(figure));
    written.push_back(path);
  };
  for (size_t m = 0; m < report.muscleNames.size(); ++m) {
    const std::string stem = toPlotFileStem(report.muscleNames[m]);
    write("activation_" + stem + ".svg", makeActivationFigure(report, m));
    write("tendon_force_" + stem + ".svg", makeTendonForceFigure(report, m));
  }
  if (forward != nullptr) written.push_back(writeDriftPlot(dir, *forward));
  return written;
}

std::string writeDriftPlot(const std::string& dir, const ForwardReport& forward) {
  createPlotDirectory(dir);
  const std::string path = (std::filesystem::path(dir) / "drift.svg").string();
  writeFileAtomically(path, renderSvg(makeDriftFigure(forward)));
  return path;
}

}  // namespace musco
