#include "solve/problem_file.hpp"

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "solve/toml_table.hpp"

namespace musco {
namespace {

namespace fs = std::filesystem;

struct Reader {
  std::string file;
  fs::path base;

  std::string resolve(const std::string& path) const {
    if (path.empty() || fs::path(path).is_absolute()) return path;
    return (base / path).lexically_normal().string();
  }

  void readModel(TomlTable t, ProblemFile& p) const {
    const std::optional<std::string> model = t.getString("file");
    if (!model || model->empty()) t.fail("file", "required: the model (.osim)");
    p.model = resolve(*model);
    p.weld = t.getStringList("weld");
    p.actuators = resolve(t.getString("actuators").value_or(""));
    p.reserves = t.getNumber("reserves");
    if (p.reserves && !(*p.reserves > 0))
      t.fail("reserves", "expected a positive optimal force (N·m or N)");
    p.reserveBound = t.getNumber("reserve-bound");
    if (p.reserveBound && !p.reserves) t.fail("reserve-bound", "needs model.reserves");
    if (p.reserveBound && !(*p.reserveBound > 0))
      t.fail("reserve-bound", "expected a positive bound on the reserve controls");
    p.removeMuscles = t.getBoolean("remove-muscles").value_or(false);
    p.tendon = t.getString("tendon").value_or("model");
    if (p.tendon != "model" && p.tendon != "rigid" && p.tendon != "compliant")
      t.fail("tendon", "expected 'model', 'rigid' or 'compliant', got '" + p.tendon + "'");
    p.ignorePassive = t.getBoolean("ignore-passive").value_or(false);
    t.checkNoUnknownKeys(
        "file, weld, actuators, reserves, reserve-bound, remove-muscles, tendon, ignore-passive");
  }

  void readDynamics(TomlTable t, ProblemFile& p) const {
    p.dynamicsMode = t.getString("mode").value_or("explicit");
    if (p.dynamicsMode != "explicit" && p.dynamicsMode != "implicit")
      t.fail("mode", "expected 'explicit' or 'implicit', got '" + p.dynamicsMode + "'");
    t.checkNoUnknownKeys("mode");
  }

  void readTranscription(TomlTable t, ProblemFile& p) const {
    const std::string scheme = t.getString("scheme").value_or("hermite-simpson");
    if (scheme == "hermite-simpson")
      p.transcription.scheme = Scheme::HermiteSimpson;
    else if (scheme == "trapezoidal")
      p.transcription.scheme = Scheme::Trapezoidal;
    else
      t.fail("scheme", "expected 'hermite-simpson' or 'trapezoidal', got '" + scheme + "'");
    const std::optional<double> interval = t.getNumber("mesh-interval");
    const std::optional<int> intervals = t.getInteger("num-intervals");
    if (interval && intervals)
      t.fail("num-intervals", "give mesh-interval or num-intervals, not both");
    if (interval) {
      if (!(*interval > 0)) t.fail("mesh-interval", "expected a positive interval (s)");
      p.transcription.meshInterval = *interval;
    }
    if (intervals) {
      if (*intervals < 1) t.fail("num-intervals", "expected a positive integer");
      p.transcription.numIntervals = *intervals;
    }
    t.checkNoUnknownKeys("scheme, mesh-interval, num-intervals");
  }

  void readTime(TomlTable t, ProblemFile& p) const {
    p.initialTime = t.getNumber("initial").value_or(0.0);
    const std::optional<Bounds> final = t.getBounds("final");
    if (!final) t.fail("final", "required: the final time (s), a number or [lower, upper] (free)");
    const std::optional<double> guess = t.getNumber("final-guess");
    if (final->lower == final->upper) {
      if (guess) t.fail("final-guess", "only with a free final time (final = [lower, upper])");
      p.finalTime = final->lower;
    } else {
      if (!(final->lower > p.initialTime) || !std::isfinite(final->upper))
        t.fail("final", "a free final time needs finite bounds above time.initial");
      p.finalTimeBounds = final;
      p.finalTime = guess.value_or(0.5 * (final->lower + final->upper));
      if (guess && (*guess < final->lower || *guess > final->upper))
        t.fail("final-guess", "must lie within time.final's bounds");
    }
    if (!(p.finalTime > p.initialTime))
      t.fail("final", "the final time must exceed the initial time (" +
                          std::to_string(p.initialTime) + " s)");
    t.checkNoUnknownKeys("initial, final, final-guess");
  }

  void readBounds(TomlTable t, ProblemFile& p) const {
    for (const std::string& path : t.keys()) {
      VariableBoundsEntry b;
      b.path = path;
      b.where = {t.qualify(path), t.lineOf(path)};
      if (!t.isTable(path)) {  // "<path>" = [lo, hi] or a number: the bounds alone
        b.bounds = t.getBounds(path);
        p.bounds.push_back(std::move(b));
        continue;
      }
      std::optional<TomlTable> entry = t.getTable(path);
      b.bounds = entry->getBounds("bounds");
      b.initial = entry->getBounds("initial");
      b.final = entry->getBounds("final");
      entry->checkNoUnknownKeys("bounds, initial, final");
      p.bounds.push_back(std::move(b));
    }
  }

  void readWeights(TomlTable& t, GoalEntry& g) const {
    std::optional<TomlTable> weights = t.getTable("weights");
    if (!weights) return;
    g.weightsWhere = {t.qualify("weights"), t.lineOf("weights")};
    for (const std::string& key : weights->keys()) {
      const double w = *weights->getNumber(key);
      if (!(w >= 0)) weights->fail(key, "expected a weight >= 0");
      g.weights.push_back({key, w});
    }
  }

  void readGoal(const std::string& name, TomlTable t, ProblemFile& p) const {
    GoalEntry g;
    g.name = name;
    g.where = {"key '" + std::string("goals.") + name + "'", t.line()};
    const std::optional<std::string> type = t.getString("type");
    if (!type) t.fail("type", "required: control-effort, final-time or state-tracking");
    const std::string mode = t.getString("mode").value_or("cost");
    if (mode == "endpoint-constraint")
      g.mode = GoalMode::EndpointConstraint;
    else if (mode != "cost")
      t.fail("mode", "expected 'cost' or 'endpoint-constraint', got '" + mode + "'");
    if (*type == "control-effort") {
      g.type = GoalType::ControlEffort;
      readWeights(t, g);
    } else if (*type == "final-time") {
      g.type = GoalType::FinalTime;
    } else if (*type == "state-tracking") {
      g.type = GoalType::StateTracking;
      const std::optional<std::string> reference = t.getString("reference");
      if (!reference) t.fail("reference", "required: the reference table (.sto or .mot)");
      g.reference = resolve(*reference);
      g.allowUnusedColumns = t.getBoolean("allow-unused-columns").value_or(false);
      readWeights(t, g);
    } else {
      t.fail("type", "expected control-effort, final-time or state-tracking, got '" + *type + "'");
    }
    if (g.mode == GoalMode::EndpointConstraint) {
      if (g.type != GoalType::FinalTime)
        t.fail("mode", "only a final-time goal has an endpoint-constraint form");
      g.bounds = t.getBounds("bounds");
      if (!g.bounds) t.fail("bounds", "required by mode = 'endpoint-constraint': t_f − t_0 bounds");
    } else {
      g.weight = t.getNumber("weight").value_or(1.0);
      if (!(g.weight >= 0)) t.fail("weight", "expected a weight >= 0");
    }
    t.checkNoUnknownKeys(g.type == GoalType::FinalTime ? "type, mode, weight, bounds"
                         : g.type == GoalType::ControlEffort
                             ? "type, mode, weight, weights"
                             : "type, mode, weight, weights, reference, allow-unused-columns");
    p.goals.push_back(std::move(g));
  }

  void readSolver(TomlTable t, ProblemFile& p) const {
    p.tolerance = t.getNumber("tolerance").value_or(p.tolerance);
    if (!(p.tolerance > 0)) t.fail("tolerance", "expected a positive tolerance");
    p.constraintTolerance = t.getNumber("constraint-tolerance").value_or(p.constraintTolerance);
    if (!(p.constraintTolerance > 0))
      t.fail("constraint-tolerance", "expected a positive tolerance");
    p.maxIterations = t.getInteger("max-iterations").value_or(p.maxIterations);
    if (p.maxIterations < 0) t.fail("max-iterations", "expected an integer >= 0");
    p.hessian = t.getString("hessian").value_or(p.hessian);
    if (p.hessian != "limited-memory" && p.hessian != "exact")
      t.fail("hessian", "expected 'limited-memory' or 'exact', got '" + p.hessian + "'");
    t.checkNoUnknownKeys("tolerance, constraint-tolerance, max-iterations, hessian");
  }
};

}  // namespace

ProblemFile readProblemFile(const std::string& path) {
  const toml::table root = parseTomlFile(path, "problem file");
  const Reader reader{path, fs::path(path).parent_path()};
  ProblemFile p;
  p.file = path;
  TomlTable t(root, path, "");
  std::optional<TomlTable> model = t.getTable("model");
  if (!model) throw InputError(path, 0, "table [model] is required (model.file: the .osim)");
  reader.readModel(*model, p);
  if (auto d = t.getTable("dynamics")) reader.readDynamics(*d, p);
  if (auto tr = t.getTable("transcription")) reader.readTranscription(*tr, p);
  std::optional<TomlTable> time = t.getTable("time");
  if (!time) throw InputError(path, 0, "table [time] is required (time.final)");
  reader.readTime(*time, p);
  if (auto b = t.getTable("bounds")) reader.readBounds(*b, p);
  if (auto goals = t.getTable("goals"))
    for (const std::string& name : goals->keys()) reader.readGoal(name, *goals->getTable(name), p);
  if (auto guess = t.getTable("initial-guess")) {
    p.guessFile = reader.resolve(guess->getString("file").value_or(""));
    guess->checkNoUnknownKeys("file");
  }
  if (auto s = t.getTable("solver")) reader.readSolver(*s, p);
  if (auto o = t.getTable("output")) {
    p.output = reader.resolve(o->getString("solution").value_or(""));
    o->checkNoUnknownKeys("solution");
  }
  t.checkNoUnknownKeys(
      "model, dynamics, transcription, time, bounds, goals, initial-guess, solver, output");
  return p;
}

}  // namespace musco
