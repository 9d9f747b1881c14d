#include "solve/problem_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "nlp/ipopt_solver.hpp"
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
      // An endpoint outside the variable's own bounds contradicts them: no trajectory within
      // the bounds can start or end there.
      for (const char* end : {"initial", "final"}) {
        const std::optional<Bounds>& e = end[0] == 'i' ? b.initial : b.final;
        if (b.bounds && e && (e->lower < b.bounds->lower || e->upper > b.bounds->upper))
          entry->fail(end, fmt::format("[{}, {}] lies outside the variable's bounds [{}, {}]",
                                       e->lower, e->upper, b.bounds->lower, b.bounds->upper));
      }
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

  void readPairs(TomlTable& t, GoalEntry& g) const {
    for (const std::string& v : t.getStringList("variables"))
      g.pairs.push_back({v, v, false, {t.qualify("variables"), t.lineOf("variables")}});
    for (TomlTable pair : t.getTableList("pairs")) {
      PeriodicityEntry e;
      const std::optional<std::string> initial = pair.getString("initial");
      const std::optional<std::string> final = pair.getString("final");
      if (!initial) pair.fail("initial", "required: the variable whose initial value is compared");
      e.initial = *initial;
      e.final = final.value_or(*initial);
      e.negate = pair.getBoolean("negate").value_or(false);
      e.where = {pair.qualify("initial"), pair.lineOf("initial")};
      pair.checkNoUnknownKeys("initial, final, negate");
      g.pairs.push_back(std::move(e));
    }
    if (g.pairs.empty())
      t.fail("variables",
             "a periodicity goal needs variables = [...] or pairs = [{ initial, final }]");
  }

  void readGoal(const std::string& name, TomlTable t, ProblemFile& p) const {
    static const char* kTypes =
        "control-effort, final-time, state-tracking, periodicity, average-speed, "
        "sum-squared-states, implicit-accelerations or multiplier-penalty";
    GoalEntry g;
    g.name = name;
    g.where = {"key '" + std::string("goals.") + name + "'", t.line()};
    const std::optional<std::string> type = t.getString("type");
    if (!type) t.fail("type", std::string("required: ") + kTypes);
    std::string keys = "type, mode, weight";
    if (*type == "control-effort") {
      g.type = GoalType::ControlEffort;
      readWeights(t, g);
      keys += ", weights";
    } else if (*type == "final-time") {
      g.type = GoalType::FinalTime;
      keys += ", bounds";
    } else if (*type == "state-tracking") {
      g.type = GoalType::StateTracking;
      const std::optional<std::string> reference = t.getString("reference");
      if (!reference) t.fail("reference", "required: the reference table (.sto or .mot)");
      g.reference = resolve(*reference);
      g.allowUnusedColumns = t.getBoolean("allow-unused-columns").value_or(false);
      readWeights(t, g);
      keys += ", weights, reference, allow-unused-columns";
    } else if (*type == "periodicity") {
      g.type = GoalType::Periodicity;
      g.mode = GoalMode::EndpointConstraint;  // Moco's default for this goal
      readPairs(t, g);
      keys += ", variables, pairs";
    } else if (*type == "average-speed") {
      g.type = GoalType::AverageSpeed;
      const std::optional<std::string> coordinate = t.getString("coordinate");
      if (!coordinate)
        t.fail("coordinate", "required: the coordinate's path /jointset/<joint>/<coord>");
      g.coordinate = *coordinate;
      const std::optional<double> speed = t.getNumber("speed");
      if (!speed || !std::isfinite(*speed))
        t.fail("speed", "required: the average speed (m/s or rad/s), a finite number");
      g.speed = *speed;
      keys += ", coordinate, speed";
    } else if (*type == "sum-squared-states") {
      g.type = GoalType::SumSquaredStates;
      readWeights(t, g);
      keys += ", weights";
    } else if (*type == "implicit-accelerations") {
      g.type = GoalType::ImplicitAccelerations;
    } else if (*type == "multiplier-penalty") {
      g.type = GoalType::MultiplierPenalty;
    } else {
      t.fail("type", "expected " + std::string(kTypes) + ", got '" + *type + "'");
    }
    if (const std::optional<std::string> mode = t.getString("mode")) {
      if (*mode == "endpoint-constraint")
        g.mode = GoalMode::EndpointConstraint;
      else if (*mode == "cost")
        g.mode = GoalMode::Cost;
      else
        t.fail("mode", "expected 'cost' or 'endpoint-constraint', got '" + *mode + "'");
    }
    const bool endpointForm = g.type == GoalType::FinalTime || g.type == GoalType::Periodicity ||
                              g.type == GoalType::AverageSpeed;
    if (g.mode == GoalMode::EndpointConstraint) {
      if (!endpointForm)
        t.fail("mode",
               "only final-time, periodicity and average-speed goals have an "
               "endpoint-constraint form");
      if (t.getNumber("weight"))
        t.fail("weight", "a goal in mode 'endpoint-constraint' has no weight");
      if (g.type == GoalType::FinalTime) {
        g.bounds = t.getBounds("bounds");
        if (!g.bounds)
          t.fail("bounds", "required by mode = 'endpoint-constraint': t_f − t_0 bounds");
      }
    } else {
      g.weight = t.getNumber("weight").value_or(1.0);
      if (!(g.weight >= 0) || !std::isfinite(g.weight)) t.fail("weight", "expected a weight >= 0");
    }
    t.checkNoUnknownKeys(keys);
    p.goals.push_back(std::move(g));
  }

  void readConstraint(const std::string& name, TomlTable t, ProblemFile& p) const {
    ConstraintEntry c;
    c.name = name;
    c.where = {"key 'constraints." + name + "'", t.line()};
    const std::optional<std::string> type = t.getString("type");
    if (!type || *type != "point-on-line")
      t.fail("type", "expected 'point-on-line' (the only kinematic constraint so far)");
    const std::optional<std::string> body = t.getString("body");
    if (!body) t.fail("body", "required: the body whose station is held on the line");
    c.body = *body;
    auto vector3 = [&](const std::string& key) {  // absent: the origin
      const std::vector<double> v = t.getVector(key, 3);
      return v.empty() ? std::array<double, 3>{0, 0, 0} : std::array<double, 3>{v[0], v[1], v[2]};
    };
    c.station = vector3("station");
    c.point = vector3("point");
    const std::vector<std::vector<double>> normals = t.getVectorList("normals", 3);
    if (normals.empty() || normals.size() > 2)
      t.fail("normals", "required: one or two unit normals of the line, [x, y, z] or [[…], […]]");
    for (const std::vector<double>& n : normals) {
      const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (std::abs(norm - 1) > 1e-9) t.fail("normals", "each normal must have unit length");
      c.normals.push_back({n[0], n[1], n[2]});
    }
    if (c.normals.size() == 2) {
      const auto& a = c.normals[0];
      const auto& b = c.normals[1];
      if (std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) > 1e-9)
        t.fail("normals", "the two normals must be orthogonal");
    }
    t.checkNoUnknownKeys("type, body, station, point, normals");
    p.constraints.push_back(std::move(c));
  }

  void readPathConstraint(const std::string& name, TomlTable t, ProblemFile& p) const {
    PathConstraintEntry c;
    c.name = name;
    c.where = {"key 'path-constraints." + name + "'", t.line()};
    const std::optional<std::string> type = t.getString("type");
    if (!type || *type != "linear")
      t.fail("type", "expected 'linear' (lo <= sum of coefficient * variable <= hi)");
    std::optional<TomlTable> terms = t.getTable("terms");
    if (!terms) t.fail("terms", "required: { \"<variable path>\" = coefficient, … }");
    c.termsWhere = {t.qualify("terms"), t.lineOf("terms")};
    for (const std::string& key : terms->keys()) {
      const double coefficient = *terms->getNumber(key);
      if (!std::isfinite(coefficient)) terms->fail(key, "expected a finite coefficient");
      c.terms.push_back({key, coefficient});
    }
    if (c.terms.empty()) t.fail("terms", "needs at least one variable");
    const std::optional<Bounds> bounds = t.getBounds("bounds");
    if (!bounds) t.fail("bounds", "required: [lower, upper] (inf allowed) or a number (equality)");
    c.bounds = *bounds;
    c.atMidpoints = t.getBoolean("at-midpoints").value_or(false);
    t.checkNoUnknownKeys("type, terms, bounds, at-midpoints");
    p.pathConstraints.push_back(std::move(c));
  }

  void readParameters(TomlTable t, ProblemFile& p) const {
    for (const std::string& path : t.keys()) {
      ParameterEntry e;
      e.path = path;
      e.where = {t.qualify(path), t.lineOf(path)};
      std::optional<TomlTable> entry = t.getTable(path);
      const std::optional<Bounds> bounds = entry->getBounds("bounds");
      if (!bounds || !std::isfinite(bounds->lower) || !std::isfinite(bounds->upper))
        entry->fail("bounds", "required: finite [lower, upper] of the parameter");
      e.bounds = *bounds;
      e.guess = entry->getNumber("guess");
      if (e.guess && (*e.guess < bounds->lower || *e.guess > bounds->upper))
        entry->fail("guess", "must lie within the parameter's bounds");
      entry->checkNoUnknownKeys("bounds, guess");
      p.parameters.push_back(std::move(e));
    }
  }

  void readSolver(TomlTable t, ProblemFile& p) const {
    p.tolerance = t.getNumber("tolerance").value_or(p.tolerance);
    if (!(p.tolerance > 0)) t.fail("tolerance", "expected a positive tolerance");
    p.constraintTolerance = t.getNumber("constraint-tolerance").value_or(p.constraintTolerance);
    if (!(p.constraintTolerance > 0))
      t.fail("constraint-tolerance", "expected a positive tolerance");
    p.maxIterations = t.getInteger("max-iterations").value_or(p.maxIterations);
    if (p.maxIterations < 0) t.fail("max-iterations", "expected an integer >= 0");
    if (const std::optional<double> maxTime = t.getNumber("max-time")) {
      if (!(*maxTime > 0 && *maxTime <= 1e9))
        t.fail("max-time", "expected a wall-clock limit in seconds, in (0, 1e9]");
      p.maxTime = *maxTime;
    }
    p.hessian = t.getString("hessian").value_or(p.hessian);
    if (p.hessian != "limited-memory" && p.hessian != "exact" && p.hessian != "exact-analytic")
      t.fail("hessian",
             "expected 'limited-memory', 'exact' or 'exact-analytic', got '" + p.hessian + "'");
    p.transcription.threads = t.getInteger("threads").value_or(p.transcription.threads);
    if (p.transcription.threads < 0) t.fail("threads", "expected an integer >= 0 (0: default)");
    for (const std::string& entry : t.getStringList("ipopt-option")) {
      std::pair<std::string, std::string> option;
      if (!splitIpoptOption(entry, option))
        t.fail("ipopt-option", "expected NAME=VALUE entries, got '" + entry + "'");
      const std::string reason = checkIpoptOption(option.first, option.second);
      if (!reason.empty()) t.fail("ipopt-option", "'" + entry + "': " + reason);
      p.ipoptOptions.push_back(std::move(option));
    }
    t.checkNoUnknownKeys(
        "tolerance, constraint-tolerance, max-iterations, max-time, hessian, threads, "
        "ipopt-option");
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
  if (auto parameters = t.getTable("parameters")) reader.readParameters(*parameters, p);
  if (auto constraints = t.getTable("constraints"))
    for (const std::string& name : constraints->keys())
      reader.readConstraint(name, *constraints->getTable(name), p);
  if (auto path = t.getTable("path-constraints"))
    for (const std::string& name : path->keys())
      reader.readPathConstraint(name, *path->getTable(name), p);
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
      "model, dynamics, transcription, time, bounds, goals, parameters, constraints, "
      "path-constraints, initial-guess, solver, output");
  return p;
}

}  // namespace musco
