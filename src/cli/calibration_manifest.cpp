#include "cli/calibration_manifest.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <set>

#include "cli/inverse_cli.hpp"
#include "cli/setup_file.hpp"
#include "cli/setup_writer.hpp"
#include "common/error.hpp"
#include "solve/toml_table.hpp"

namespace musco::cli {
namespace {

const char* const kCalibrateKeys =
    "muscles, parameters, optimal-fiber-length-bounds, tendon-slack-length-bounds, "
    "tendon-stiffness-bounds, regularization, fiber-length-weight";

CalibrationSpec readSpec(TomlTable t) {
  CalibrationSpec spec;
  spec.muscles = t.getStringList("muscles");
  if (spec.muscles.empty()) t.fail("muscles", "expected the names of the muscles to calibrate");
  std::set<std::string> seen;
  for (const std::string& m : spec.muscles)
    if (!seen.insert(m).second) t.fail("muscles", "'" + m + "' is listed twice");
  const std::vector<std::string> parameters = t.getStringList("parameters");
  if (!parameters.empty()) {
    std::fill(std::begin(spec.estimate), std::end(spec.estimate), false);
    for (const std::string& p : parameters) {
      bool known = false;
      for (int k = 0; k < kNumMuscleParameters; ++k)
        if (p == toString(static_cast<MuscleParameter>(k))) spec.estimate[k] = known = true;
      if (!known)
        t.fail("parameters", "'" + p +
                                 "': expected optimal_fiber_length, tendon_slack_length or "
                                 "tendon_stiffness");
    }
  }
  auto bounds = [&](const std::string& name, Bounds& out) {
    std::string k = name;  // dashes, or underscores
    std::optional<Bounds> b = t.getBounds(k);
    if (!b) {
      std::replace(k.begin(), k.end(), '-', '_');
      b = t.getBounds(k);
    }
    if (b) {
      if (!(b->lower > 0) || !(b->upper < 10) || b->lower > 1 || b->upper < 1)
        t.fail(k, "expected scale factors [lower, upper] with 0 < lower ≤ 1 ≤ upper < 10");
      out = *b;
    }
  };
  bounds("optimal-fiber-length-bounds", spec.optimalFiberLengthScale);
  bounds("tendon-slack-length-bounds", spec.tendonSlackLengthScale);
  bounds("tendon-stiffness-bounds", spec.tendonStiffnessScale);
  if (const std::optional<double> w = t.getNumber("regularization")) {
    if (!(*w >= 0) || !std::isfinite(*w)) t.fail("regularization", "expected a weight ≥ 0");
    spec.regularization = *w;
  }
  std::optional<double> weight = t.getNumber("fiber-length-weight");
  if (!weight) weight = t.getNumber("fiber_length_weight");
  if (weight) {
    if (!(*weight >= 0) || !std::isfinite(*weight))
      t.fail("fiber-length-weight", "expected a weight ≥ 0");
    spec.fiberLengthWeight = *weight;
  }
  t.checkNoUnknownKeys(kCalibrateKeys);
  return spec;
}

/// The key names of a table (dashes), for skipping them in another table's arguments.
std::set<std::string> keysOf(const toml::table& table) {
  std::set<std::string> keys;
  for (const auto& [k, node] : table) {
    std::string name(k.str());
    std::replace(name.begin(), name.end(), '_', '-');
    keys.insert(name);
  }
  return keys;
}

std::string resolved(const std::string& path, const std::string& relativeTo) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(relativeTo).parent_path() / path).lexically_normal().string();
}

InverseOptions parseTrialOptions(const std::vector<std::string>& given, const std::string& where) {
  CLI::App app{"", "calibrate trial"};
  InverseProblemOptions o;
  addInverseProblemOptions(&app, o);
  const SetupKeys keys{"inverse", setupKeysOf(app)};
  std::vector<std::string> args = expandSetupFile(given, &keys);
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw InputError(where + ": " + e.what());
  }
  try {
    resolveInverseProblemOptions(o);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  return o.inverse;
}

}  // namespace

CalibrationManifest readCalibrationManifest(const std::string& path) {
  CalibrationManifest m;
  m.file = path;
  const toml::table root = parseTomlFile(path, "calibration manifest");
  TomlTable top(root, path, "");
  std::optional<std::string> setup = top.getString("setup");
  if (setup) *setup = resolved(*setup, path);
  std::optional<TomlTable> calibrate = top.getTable("calibrate");
  if (!calibrate) throw InputError(path, "[calibrate]", "expected this table (muscles = [...])");
  m.spec = readSpec(*calibrate);
  std::vector<TomlTable> trialTables = top.getTableList("trial");
  if (trialTables.empty()) throw InputError(path, "[[trial]]", "expected one table per trial");

  // The top level's inverse options: every key but these three.
  toml::table common = root;
  for (const char* k : {"setup", "calibrate", "trial"}) common.erase(k);
  CLI::App probe{"", "probe"};
  InverseProblemOptions unused;
  addInverseProblemOptions(&probe, unused);
  const SetupKeys keys{"inverse", setupKeysOf(probe)};

  const toml::array* trialArray = root["trial"].as_array();
  std::set<std::string> names;
  for (size_t i = 0; i < trialTables.size(); ++i) {
    TomlTable& t = trialTables[i];
    CalibrationTrialOptions trial;
    const std::optional<std::string> name = t.getString("name");
    if (!name || name->empty()) t.fail("name", "every trial needs a name");
    if (name->find_first_of("/\\") != std::string::npos || *name == "." || *name == "..")
      t.fail("name", "'" + *name + "' cannot name a file");
    if (!names.insert(*name).second) t.fail("name", "two trials are named '" + *name + "'");
    trial.name = *name;
    std::optional<std::string> trialSetup = t.getString("setup");
    if (trialSetup) *trialSetup = resolved(*trialSetup, path);
    std::optional<std::string> fiberLengths = t.getString("fiber-lengths");
    if (!fiberLengths) fiberLengths = t.getString("fiber_lengths");
    if (fiberLengths) trial.fiberLengths = resolved(*fiberLengths, path);
    toml::table own = trialArray ? *trialArray->get(i)->as_table() : toml::table{};
    for (const char* k : {"name", "setup", "fiber-lengths", "fiber_lengths"}) own.erase(k);
    std::vector<std::string> args;
    if (trialSetup || setup) args.push_back(trialSetup ? *trialSetup : *setup);
    for (std::string& a : tableArguments(common, path, &keys, keysOf(own))) args.push_back(a);
    for (std::string& a : tableArguments(own, path, &keys)) args.push_back(a);
    const std::string where = fmt::format("{}:{}: trial '{}'", path, t.line(), trial.name);
    trial.inverse = parseTrialOptions(args, where);
    if (!trial.inverse.t0 || !trial.inverse.t1)
      throw InputError(where + ": expected t0 and t1 (each trial's window)");
    m.trials.push_back(std::move(trial));
  }
  // One number of mesh intervals for all: each window cut into N equal intervals.
  double longest = 0, interval = m.trials.front().inverse.meshInterval;
  for (const CalibrationTrialOptions& t : m.trials)
    longest = std::max(longest, *t.inverse.t1 - *t.inverse.t0);
  if (!(interval > 0) || !(longest > 0))
    throw InputError(path, "mesh-interval",
                     "expected windows t1 > t0 and a positive mesh interval");
  const double intervals = std::ceil(longest / interval - 1e-9);
  for (CalibrationTrialOptions& t : m.trials)
    t.inverse.meshInterval = (*t.inverse.t1 - *t.inverse.t0) / intervals;
  return m;
}

}  // namespace musco::cli
