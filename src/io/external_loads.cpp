#include "io/external_loads.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <pugixml.hpp>
#include <set>

#include "common/error.hpp"
#include "common/log.hpp"
#include "io/table_reader.hpp"
#include "io/text.hpp"

namespace musco {

namespace {

namespace fs = std::filesystem;
using internal::trim;

struct XmlContext {
  const std::string& path;
  const std::string& text;
  int line(const pugi::xml_node& node) const {
    return internal::lineOfOffset(text, static_cast<size_t>(node.offset_debug()));
  }
};

std::string childText(const pugi::xml_node& parent, const char* name) {
  return std::string(trim(parent.child(name).text().get()));
}

bool parseBool(const XmlContext& xml, const pugi::xml_node& parent, const char* name, bool fallback,
               const std::string& where) {
  const pugi::xml_node node = parent.child(name);
  if (!node) return fallback;
  const std::string value = internal::lowercase(trim(node.text().get()));
  if (value == "true" || value == "1") return true;
  if (value == "false" || value == "0") return false;
  throw InputError(xml.path, xml.line(node),
                   fmt::format("{}: <{}> expected true or false, found '{}'", where, name,
                               std::string(trim(node.text().get()))));
}

std::string listLabels(const Table& table) {
  std::string out = "time";
  for (const auto& label : table.labels) out += ", " + label;
  return out;
}

void resolveColumns(const ExternalLoads& loads, ExternalForceSpec& force, const char* what,
                    const std::string& identifier, std::array<Eigen::Index, 3>& columns) {
  if (identifier.empty()) return;
  const std::vector<Eigen::Index> found = columnsWithPrefix(loads.data, identifier);
  if (found.size() != 3) {
    std::string matched;
    for (Eigen::Index j : found)
      matched += (matched.empty() ? "" : ", ") + loads.data.labels[static_cast<size_t>(j)];
    throw InputError(
        loads.sourceFile, force.line,
        fmt::format("ExternalForce '{}': {} '{}' matches {} column{} of '{}'{}: expected "
                    "exactly 3 columns starting with it (x, y, z). The columns are: {}",
                    force.name, what, identifier, found.size(), found.size() == 1 ? "" : "s",
                    loads.dataFile, matched.empty() ? "" : " (" + matched + ")",
                    listLabels(loads.data)));
  }
  std::copy(found.begin(), found.end(), columns.begin());
  // The reader keeps NaN cells; the columns a force reads must be finite, and of a size some
  // measurement can have: no ground reaction force (N), free torque (N·m) or centre of pressure
  // (m) comes near 10^6, while a corrupt 1e290 went through inverse dynamics as 4e288 N·m and
  // kept Ipopt in restoration for its 3000 iterations (37 s) before failing.
  constexpr double kMaxLoadMagnitude = 1e6;
  for (Eigen::Index j : columns)
    for (Eigen::Index i = 0; i < loads.data.numRows(); ++i) {
      const double v = loads.data.data(i, j);
      if (std::abs(v) <= kMaxLoadMagnitude) continue;
      throw InputError(
          loads.dataFile, "column '" + loads.data.labels[static_cast<size_t>(j)] + "'",
          fmt::format("value {} at time {:g}: expected {} (read by ExternalForce '{}', {} '{}')", v,
                      loads.data.time[i],
                      std::isfinite(v) ? fmt::format("a magnitude of at most {:g} (N, N·m or m): "
                                                     "a corrupt cell, or a table in other units",
                                                     kMaxLoadMagnitude)
                                       : std::string("a finite number"),
                      force.name, what, identifier));
    }
}

ExternalForceSpec readForce(const XmlContext& xml, const pugi::xml_node& node) {
  ExternalForceSpec force;
  force.line = xml.line(node);
  force.name = std::string(trim(node.attribute("name").value()));
  const std::string where = "ExternalForce '" + force.name + "'";
  if (force.name.empty())
    throw InputError(xml.path, force.line, "ExternalForce without a name attribute");
  force.appliesForce = parseBool(xml, node, "appliesForce", true, where) &&
                       !parseBool(xml, node, "isDisabled", false, where);
  force.appliedToBody = childText(node, "applied_to_body");
  if (force.appliedToBody.empty())
    throw InputError(xml.path, force.line,
                     where + ": <applied_to_body> is missing or empty: expected a body name");
  const std::string forceFrame = childText(node, "force_expressed_in_body");
  const std::string pointFrame = childText(node, "point_expressed_in_body");
  if (!forceFrame.empty()) force.forceExpressedInBody = forceFrame;
  if (!pointFrame.empty()) force.pointExpressedInBody = pointFrame;
  force.forceIdentifier = childText(node, "force_identifier");
  force.pointIdentifier = childText(node, "point_identifier");
  force.torqueIdentifier = childText(node, "torque_identifier");
  if (force.forceIdentifier.empty() && force.torqueIdentifier.empty())
    throw InputError(xml.path, force.line,
                     where +
                         ": expected a <force_identifier> or a <torque_identifier> (a "
                         "column prefix), found neither");
  return force;
}

}  // namespace

std::vector<Eigen::Index> columnsWithPrefix(const Table& table, const std::string& prefix) {
  std::vector<Eigen::Index> columns;
  for (Eigen::Index j = 0; j < table.numColumns(); ++j)
    if (internal::startsWith(table.labels[static_cast<size_t>(j)], prefix)) columns.push_back(j);
  return columns;
}

ExternalLoads readExternalLoads(const std::string& path) {
  const std::string text = internal::readFile(path, "ExternalLoads file");
  const XmlContext xml{path, text};
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed)
    throw InputError(path, internal::lineOfOffset(text, static_cast<size_t>(parsed.offset)),
                     std::string("malformed XML: ") + parsed.description());

  ExternalLoads loads;
  loads.sourceFile = path;
  pugi::xml_node root = doc.document_element();
  pugi::xml_node element = root;
  if (std::string(root.name()) == "OpenSimDocument") {
    loads.documentVersion = root.attribute("Version").as_int(0);
    element = root.child("ExternalLoads");
    if (!element) {
      const pugi::xml_node first =
          root.find_child([](const pugi::xml_node& n) { return n.type() == pugi::node_element; });
      throw InputError(path, xml.line(root),
                       std::string("expected an <ExternalLoads> element in <OpenSimDocument>, "
                                   "found ") +
                           (first ? "<" + std::string(first.name()) + ">" : "none"));
    }
  } else if (std::string(root.name()) != "ExternalLoads") {
    throw InputError(path, xml.line(root),
                     "expected an <OpenSimDocument> holding <ExternalLoads>, found <" +
                         std::string(root.name()) + ">");
  }
  loads.name = std::string(trim(element.attribute("name").value()));

  std::set<std::string> names;
  for (const pugi::xml_node& node : element.child("objects").children()) {
    if (node.type() != pugi::node_element) continue;
    if (std::string(node.name()) != "ExternalForce") {
      warning("{}:{}: <{}> in ExternalLoads ignored: only ExternalForce is supported", path,
              xml.line(node), node.name());
      continue;
    }
    ExternalForceSpec force = readForce(xml, node);
    if (!names.insert(force.name).second)
      throw InputError(path, force.line,
                       "a second ExternalForce named '" + force.name + "': expected unique names");
    loads.forces.push_back(std::move(force));
  }
  if (loads.forces.empty()) warning("{}: the ExternalLoads has no ExternalForce", path);

  const std::string kinematics = childText(element, "external_loads_model_kinematics_file");
  if (!kinematics.empty())
    warning("{}: <external_loads_model_kinematics_file> '{}' is ignored, as in OpenSim 4", path,
            kinematics);

  const pugi::xml_node datafile = element.child("datafile");
  const std::string dataName = std::string(trim(datafile.text().get()));
  if (dataName.empty())
    throw InputError(path, xml.line(datafile ? datafile : element),
                     "<datafile> is missing or empty: expected the GRF table's file name, "
                     "relative to this file's folder");
  fs::path dataPath(dataName);
  if (dataPath.is_relative()) dataPath = fs::path(path).parent_path() / dataPath;
  loads.dataFile = dataPath.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(loads.dataFile, ec))
    throw InputError(
        path, xml.line(datafile),
        "<datafile> '" + dataName + "': GRF table not found (looked for '" + loads.dataFile + "')");
  loads.data = readTable(loads.dataFile);

  for (ExternalForceSpec& force : loads.forces) {
    resolveColumns(loads, force, "force_identifier", force.forceIdentifier, force.forceColumns);
    resolveColumns(loads, force, "point_identifier", force.pointIdentifier, force.pointColumns);
    resolveColumns(loads, force, "torque_identifier", force.torqueIdentifier, force.torqueColumns);
  }
  return loads;
}

void validateBodies(ExternalLoads& loads, const std::vector<std::string>& bodyNames) {
  const auto resolve = [&bodyNames](const std::string& name) -> std::string {
    std::string bare = name;
    for (const char* prefix : {"./bodyset/", "/bodyset/", "bodyset/"})
      if (internal::startsWith(bare, prefix)) bare = bare.substr(std::string(prefix).size());
    if (bare == "ground" || bare == "/ground" || bare == "./ground") return "ground";
    if (std::find(bodyNames.begin(), bodyNames.end(), bare) != bodyNames.end()) return bare;
    return {};
  };
  for (ExternalForceSpec& force : loads.forces) {
    const std::string where = "ExternalForce '" + force.name + "'";
    const std::string body = resolve(force.appliedToBody);
    if (body.empty()) {
      std::string known;
      for (const auto& b : bodyNames) known += (known.empty() ? "" : ", ") + b;
      throw InputError(loads.sourceFile, force.line,
                       where + ": applied_to_body '" + force.appliedToBody +
                           "' is not a body of the model (bodies: ground" +
                           (known.empty() ? "" : ", " + known) + ")");
    }
    force.appliedToBody = body;
    for (auto [frame, tag] : {std::pair{&force.forceExpressedInBody, "force_expressed_in_body"},
                              std::pair{&force.pointExpressedInBody, "point_expressed_in_body"}}) {
      const std::string resolved = resolve(*frame);
      if (resolved.empty()) {
        warning("{}:{}: {}: {} '{}' is not a body of the model; using ground", loads.sourceFile,
                force.line, where, tag, *frame);
        *frame = "ground";
      } else {
        *frame = resolved;
      }
    }
  }
}

}  // namespace musco
