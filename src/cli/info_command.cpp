// `musco info FILE`: what musco reads from a table (.sto/.mot), an ExternalLoads .xml or a
// model (.osim). The kind is judged by content (io/file_kind.hpp), not by extension.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <set>

#include "cli/command_registry.hpp"
#include "cli/info_model.hpp"
#include "common/error.hpp"
#include "io/external_loads.hpp"
#include "io/file_kind.hpp"
#include "io/function_based_paths.hpp"
#include "io/table_reader.hpp"

namespace musco::cli {
namespace {

void printSampling(const Table& table, const char* indent) {
  fmt::print("{}time:      {:.10g} to {:.10g} s\n", indent, table.time.front(), table.time.back());
  if (table.numRows() < 2) {
    fmt::print("{}sampling:  a single frame\n", indent);
    return;
  }
  const TimeSampling s = table.sampling();
  if (table.isUniform())
    fmt::print("{}sampling:  uniform, step {:.6g} s ({:.6g} Hz)\n", indent, s.meanStep,
               1.0 / s.meanStep);
  else
    fmt::print("{}sampling:  non-uniform, steps {:.6g} to {:.6g} s (mean {:.6g} s, {:.6g} Hz)\n",
               indent, s.minStep, s.maxStep, s.meanStep, 1.0 / s.meanStep);
}

void printStaleCount(const Table& table, const char* key, Eigen::Index actual, const char* what) {
  const auto stated = table.metadataValue(key);
  if (stated && *stated != std::to_string(actual))
    fmt::print("note:      the header says {}={} but the file has {} {} (the data win)\n", key,
               *stated, actual, what);
}

int printTableInfo(const std::string& path) {
  const Table table = readTable(path);
  fmt::print("table:     {}\n", path);
  fmt::print("header:    {}\n", toString(table.dialect));
  if (!table.name.empty()) fmt::print("name:      {}\n", table.name);
  fmt::print("rows:      {}\n", table.numRows());
  fmt::print("columns:   {} besides time\n", table.numColumns());
  printSampling(table, "");
  const bool stated = table.metadataValue("inDegrees").has_value();
  fmt::print(
      "units:     inDegrees={}{}\n", table.inDegrees ? "yes" : "no",
      stated ? (table.inDegrees ? " (rotational coordinates in degrees; translations in m)" : "")
             : " (no inDegrees line: assumed, as OpenSim does for this header)");
  printStaleCount(table, "nRows", table.numRows(), "rows");
  printStaleCount(table, "datarows", table.numRows(), "rows");
  printStaleCount(table, "nColumns", table.numColumns() + 1, "columns with time");
  printStaleCount(table, "datacolumns", table.numColumns() + 1, "columns with time");
  const std::set<std::string> shown = {"version",  "nRows",       "nColumns", "inDegrees",
                                       "datarows", "datacolumns", "DataType"};
  for (const auto& [key, value] : table.metadata)
    if (!shown.count(key)) fmt::print("metadata:  {}={}\n", key, value);
  fmt::print("labels:\n");
  for (Eigen::Index j = 0; j < table.numColumns(); ++j)
    fmt::print("  {:4}  {}\n", j + 1, table.labels[static_cast<size_t>(j)]);
  return kSuccess;
}

std::string columnList(const Table& table, const std::array<Eigen::Index, 3>& columns) {
  return fmt::format("{}, {}, {}", table.labels[static_cast<size_t>(columns[0])],
                     table.labels[static_cast<size_t>(columns[1])],
                     table.labels[static_cast<size_t>(columns[2])]);
}

int printExternalLoadsInfo(const std::string& path) {
  const ExternalLoads loads = readExternalLoads(path);
  fmt::print("external loads: {}\n", path);
  if (!loads.name.empty()) fmt::print("name:      {}\n", loads.name);
  if (loads.documentVersion) fmt::print("version:   {}\n", loads.documentVersion);
  fmt::print("data file: {}\n", loads.dataFile);
  fmt::print("header:    {}\n", toString(loads.data.dialect));
  fmt::print("rows:      {}\n", loads.data.numRows());
  fmt::print("columns:   {} besides time\n", loads.data.numColumns());
  printSampling(loads.data, "");
  fmt::print("forces:    {}\n", loads.forces.size());
  for (const ExternalForceSpec& f : loads.forces) {
    fmt::print("  {}{}\n", f.name, f.appliesForce ? "" : " (disabled)");
    fmt::print("    applied to body:    {}\n", f.appliedToBody);
    fmt::print("    force expressed in: {}\n", f.forceExpressedInBody);
    fmt::print("    point expressed in: {}\n", f.pointExpressedInBody);
    const auto print = [&](const char* what, const std::string& identifier,
                           const std::array<Eigen::Index, 3>& columns) {
      if (identifier.empty())
        fmt::print("    {:<7} (none){}\n", what,
                   std::string(what) == "point" ? ": applied at the body origin" : "");
      else
        fmt::print("    {:<7} '{}' -> {}\n", what, identifier, columnList(loads.data, columns));
    };
    print("force", f.forceIdentifier, f.forceColumns);
    print("point", f.pointIdentifier, f.pointColumns);
    print("torque", f.torqueIdentifier, f.torqueColumns);
  }
  return kSuccess;
}

int printFunctionBasedPathSetInfo(const std::string& path) {
  const std::vector<FunctionBasedPathEntry> paths = readFunctionBasedPathSet(path);
  fmt::print("FunctionBasedPathSet (OpenSim 4.5 / Moco) {}: {} path(s)\n", path, paths.size());
  for (const FunctionBasedPathEntry& p : paths) {
    const std::vector<double>& c = p.polynomial.coefficients;
    const auto nonzero = std::count_if(c.begin(), c.end(), [](double x) { return x != 0.0; });
    std::string coordinates;
    for (const std::string& q : p.coordinatePaths)
      coordinates += (coordinates.empty() ? "" : ", ") + q;
    fmt::print("  {}  polynomial of order {} in {} ({} coefficients, {} nonzero)\n", p.force,
               p.polynomial.order, coordinates, c.size(), nonzero);
  }
  return kSuccess;
}

int runInfo(const std::string& path) {
  std::string element;
  switch (detectFileKind(path, &element)) {
    case FileKind::Table:
      return printTableInfo(path);
    case FileKind::ExternalLoads:
      return printExternalLoadsInfo(path);
    case FileKind::Model:
      return printModelInfo(path);
    case FileKind::FunctionBasedPathSet:
      return printFunctionBasedPathSetInfo(path);
    case FileKind::OtherXml:
      break;
  }
  throw InputError(path, 0,
                   "expected a table (.sto/.mot), an ExternalLoads, a Model or a "
                   "FunctionBasedPathSet document, found an XML document of <" +
                       element + ">");
}

void addInfoCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "info",
      "Summarise a table (.sto/.mot: rows, columns, time range, sampling, units), an "
      "ExternalLoads .xml (forces, bodies, resolved GRF columns), a model (.osim) or a "
      "FunctionBasedPathSet .xml (paths, coordinates, orders)");
  auto path = std::make_shared<std::string>();
  command->add_option("file,--file", *path, "The file to describe")->required();
  command->callback([path] { setExitCode(runInfo(*path)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(90, addInfoCommand);

}  // namespace musco::cli
