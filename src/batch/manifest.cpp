#include "batch/manifest.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "common/error.hpp"
#include "solve/toml_table.hpp"

namespace musco::batch {
namespace {

namespace fs = std::filesystem;

int lineOf(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

/// The variables of one combination of `each`, in the order they were written.
using Bindings = std::vector<std::pair<std::string, std::string>>;

struct Reader {
  std::string file;

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(file, line, what);
  }

  std::string scalarText(const toml::node& node, const std::string& key) const {
    if (auto s = node.value_exact<std::string>()) return *s;
    if (node.is_integer()) return std::to_string(*node.value<int64_t>());
    if (auto d = node.value_exact<double>()) return fmt::format("{}", *d);
    if (auto b = node.value_exact<bool>()) return *b ? "true" : "false";
    fail(lineOf(node), "key '" + key + "': expected a string, number or boolean");
  }

  /// "walk{trial}" with trial=1 → "walk1"; `{{` and `}}` are literal braces.
  std::string substitute(const std::string& text, const Bindings& vars, int line,
                         const std::string& key) const {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
        out += c;
        ++i;
      } else if (c == '{') {
        const size_t end = text.find('}', i);
        if (end == std::string::npos)
          fail(line, "key '" + key + "': unclosed '{' in '" + text + "'");
        const std::string name = text.substr(i + 1, end - i - 1);
        const auto it =
            std::find_if(vars.begin(), vars.end(), [&](const auto& v) { return v.first == name; });
        if (it == vars.end())
          fail(line, "key '" + key + "': '{" + name + "}' is not a variable of this job's `each`" +
                         (vars.empty() ? " (it has none)" : ""));
        out += it->second;
        i = end;
      } else {
        out += c;
      }
    }
    return out;
  }

  /// `key = value` as option text; nullopt for `false` (the flag not given).
  std::optional<std::string> optionText(const toml::node& node, const std::string& key,
                                        const Bindings& vars) const {
    std::string value;
    if (const toml::array* array = node.as_array()) {
      for (const toml::node& element : *array) {
        if (!value.empty()) value += ",";
        value += scalarText(element, key);
      }
    } else if (node.is_table()) {
      fail(lineOf(node), "key '" + key + "': expected a string, number, boolean or array");
    } else if (node.is_boolean() && !*node.value<bool>()) {
      return std::nullopt;
    } else {
      value = scalarText(node, key);
    }
    return substitute(value, vars, lineOf(node), key);
  }

  static std::string optionKey(std::string key) {
    std::replace(key.begin(), key.end(), '_', '-');
    return key;
  }

  /// Every `key = value` of `table` but the `reserved` ones, in the file's order.
  std::vector<ManifestOption> options(const toml::table& table,
                                      const std::set<std::string>& reserved,
                                      const Bindings& vars) const {
    std::vector<std::pair<int, ManifestOption>> ordered;
    for (const auto& [rawKey, node] : table) {
      const std::string key(rawKey.str());
      if (reserved.count(key)) continue;
      const int line = static_cast<int>(rawKey.source().begin.line);
      if (auto text = optionText(node, key, vars))
        ordered.push_back({line, {optionKey(key), *text, line}});
    }
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<ManifestOption> out;
    for (auto& [line, option] : ordered) out.push_back(std::move(option));
    return out;
  }

  std::string requiredString(const toml::table& table, const std::string& key, int line) const {
    const toml::node* node = table.get(key);
    if (!node) fail(line, "[[job]]: key '" + key + "' is required");
    if (auto s = node->value_exact<std::string>()) return *s;
    fail(lineOf(*node), "key '" + key + "': expected a string");
  }

  /// The combinations of `each = { a = [...], b = [...] }`: the product, the last key fastest.
  std::vector<Bindings> combinations(const toml::table& job) const {
    const toml::node* node = job.get("each");
    if (!node) return {Bindings{}};
    const toml::table* each = node->as_table();
    if (!each || each->empty())
      fail(lineOf(*node),
           "key 'each': expected a table of lists, e.g. each = { trial = [\"a\", \"b\"] }");
    std::vector<std::pair<int, std::pair<std::string, std::vector<std::string>>>> lists;
    for (const auto& [rawKey, value] : *each) {
      const std::string key = "each." + std::string(rawKey.str());
      const toml::array* array = value.as_array();
      if (!array || array->empty())
        fail(lineOf(value), "key '" + key + "': expected a non-empty list of values");
      std::vector<std::string> values;
      for (const toml::node& element : *array) values.push_back(scalarText(element, key));
      lists.push_back({static_cast<int>(rawKey.source().begin.line) * 10000 +
                           static_cast<int>(rawKey.source().begin.column),
                       {std::string(rawKey.str()), values}});
    }
    std::sort(lists.begin(), lists.end());
    std::vector<Bindings> out{Bindings{}};
    for (const auto& [where, list] : lists) {
      std::vector<Bindings> next;
      for (const Bindings& b : out)
        for (const std::string& v : list.second) {
          next.push_back(b);
          next.back().push_back({list.first, v});
        }
      out = std::move(next);
    }
    return out;
  }
};

bool validName(const std::string& name) {
  return !name.empty() && name[0] != '.' && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}

const std::set<std::string> kJobKeys = {
    "name", "command", "setup", "each", "after", "run-after-failure", "run_after_failure"};

}  // namespace

std::string referencedJob(const std::string& value) {
  if (value.size() < 2 || value[0] != '@') return "";
  return value.substr(1, value.find('/') - 1);
}

std::string resolveReference(const std::string& value, const std::string& folder) {
  const std::string job = referencedJob(value);
  if (job.empty()) return value;
  const std::string rest = value.substr(1 + job.size());
  return (fs::path(folder).string() + rest);
}

Manifest readManifest(const std::string& path) {
  const toml::table root = parseTomlFile(path, "batch manifest");
  const Reader r{path};
  Manifest m;
  m.file = path;
  // Absolute, so that a job's paths, and its hash, do not depend on the working folder.
  std::error_code ec;
  m.folder = fs::absolute(path, ec).lexically_normal().parent_path().string();
  const auto inFolder = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (fs::path(m.folder) / p).lexically_normal().string();
  };
  m.results = inFolder("results");

  std::map<std::string, std::vector<ManifestOption>> defaults;
  std::vector<std::pair<const toml::table*, int>> jobTables;
  for (const auto& [rawKey, node] : root) {
    const std::string key(rawKey.str());
    const int line = static_cast<int>(rawKey.source().begin.line);
    if (key == "results") {
      const auto s = node.value_exact<std::string>();
      if (!s || s->empty()) r.fail(line, "key 'results': expected a folder name");
      m.results = inFolder(*s);
    } else if (key == "jobs") {
      const auto n = node.value_exact<int64_t>();
      if (!n || *n < 1 || *n > 1024) r.fail(line, "key 'jobs': expected an integer from 1 to 1024");
      m.concurrency = static_cast<int>(*n);
    } else if (key == "defaults") {
      const toml::table* table = node.as_table();
      if (!table) r.fail(line, "key 'defaults': expected tables [defaults.<command>]");
      for (const auto& [command, options] : *table) {
        const toml::table* t = options.as_table();
        if (!t)
          r.fail(static_cast<int>(command.source().begin.line),
                 "key 'defaults." + std::string(command.str()) +
                     "': expected a table of the command's options, [defaults." +
                     std::string(command.str()) + "]");
        defaults[std::string(command.str())] = r.options(*t, {}, {});
      }
    } else if (key == "job") {
      const toml::array* array = node.as_array();
      if (!array) r.fail(line, "key 'job': expected [[job]] tables");
      for (const toml::node& element : *array) {
        const toml::table* t = element.as_table();
        if (!t) r.fail(lineOf(element), "key 'job': expected [[job]] tables");
        jobTables.push_back({t, lineOf(element)});
      }
    } else {
      r.fail(line, "unknown key '" + key + "' (expected results, jobs, [defaults.<command>] or " +
                       "[[job]] tables)");
    }
  }
  if (jobTables.empty()) throw InputError(path, 0, "no [[job]] tables: nothing to run");

  // Expand every [[job]] by its `each`; dependencies are resolved once every name is known.
  std::map<std::string, int> byName;
  std::vector<std::vector<std::pair<std::string, int>>> wanted;  // (job name, line) per job
  for (const auto& [table, line] : jobTables) {
    const std::string nameTemplate = r.requiredString(*table, "name", line);
    const std::string command = r.requiredString(*table, "command", line);
    for (const Bindings& vars : r.combinations(*table)) {
      ManifestJob job;
      job.line = line;
      job.command = command;
      const int nameLine = lineOf(*table->get("name"));
      job.name = r.substitute(nameTemplate, vars, nameLine, "name");
      if (!validName(job.name))
        r.fail(nameLine, "key 'name': '" + job.name +
                             "' is not a folder name (letters, digits, '-', '_' and '.')");
      if (byName.count(job.name))
        r.fail(nameLine, "key 'name': a second job named '" + job.name +
                             "' (the first is on line " +
                             std::to_string(m.jobs[byName[job.name]].line) + ")" +
                             (vars.empty() ? "" : ": put every variable of `each` in the name"));
      if (const toml::node* setup = table->get("setup")) {
        const auto s = setup->value_exact<std::string>();
        if (!s) r.fail(lineOf(*setup), "key 'setup': expected a file name");
        job.setupLine = lineOf(*setup);
        job.setup = inFolder(r.substitute(*s, vars, job.setupLine, "setup"));
      }
      for (const char* key : {"run-after-failure", "run_after_failure"})
        if (const toml::node* flag = table->get(key)) {
          const auto b = flag->value_exact<bool>();
          if (!b) r.fail(lineOf(*flag), std::string("key '") + key + "': expected true or false");
          job.runAfterFailure = *b;
        }
      job.options = defaults.count(command) ? defaults[command] : std::vector<ManifestOption>{};
      for (ManifestOption& o : r.options(*table, kJobKeys, vars)) job.options.push_back(o);
      std::vector<std::pair<std::string, int>> deps;
      if (const toml::node* after = table->get("after")) {
        std::vector<std::string> names;
        if (auto s = after->value_exact<std::string>()) {
          names.push_back(*s);
        } else if (const toml::array* a = after->as_array()) {
          for (const toml::node& e : *a) {
            const auto s = e.value_exact<std::string>();
            if (!s) r.fail(lineOf(e), "key 'after': expected job names");
            names.push_back(*s);
          }
        } else {
          r.fail(lineOf(*after), "key 'after': expected a job name or a list of them");
        }
        for (const std::string& n : names)
          deps.push_back({r.substitute(n, vars, lineOf(*after), "after"), lineOf(*after)});
      }
      for (const ManifestOption& o : job.options)
        if (const std::string ref = referencedJob(o.value); !ref.empty())
          deps.push_back({ref, o.line});
      byName[job.name] = static_cast<int>(m.jobs.size());
      m.jobs.push_back(std::move(job));
      wanted.push_back(std::move(deps));
    }
  }
  for (size_t j = 0; j < m.jobs.size(); ++j)
    for (const auto& [name, line] : wanted[j]) {
      const auto it = byName.find(name);
      if (it == byName.end())
        r.fail(line, "job '" + m.jobs[j].name + "' refers to job '" + name +
                         "', which the manifest does not define");
      if (it->second == static_cast<int>(j))
        r.fail(line, "job '" + m.jobs[j].name + "' refers to itself");
      std::vector<int>& d = m.jobs[j].dependencies;
      if (std::find(d.begin(), d.end(), it->second) == d.end()) d.push_back(it->second);
    }
  topologicalOrder(m);  // throws on a cycle
  return m;
}

std::vector<int> topologicalOrder(const Manifest& m) {
  const int n = static_cast<int>(m.jobs.size());
  std::vector<int> state(n, 0), order;  // 0 new, 1 on the stack, 2 placed
  std::vector<int> stack;
  const std::function<void(int)> visit = [&](int j) {
    if (state[j] == 2) return;
    if (state[j] == 1) {
      std::string cycle;
      for (auto it = std::find(stack.begin(), stack.end(), j); it != stack.end(); ++it)
        cycle += m.jobs[*it].name + " → ";
      throw InputError(m.file, m.jobs[j].line, "dependency cycle: " + cycle + m.jobs[j].name);
    }
    state[j] = 1;
    stack.push_back(j);
    for (int d : m.jobs[j].dependencies) visit(d);
    stack.pop_back();
    state[j] = 2;
    order.push_back(j);
  };
  for (int j = 0; j < n; ++j) visit(j);
  return order;
}

}  // namespace musco::batch
