#include "solve/toml_table.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.hpp"

namespace musco {
namespace {

std::string quoteKey(const std::string& key) {
  return key.find_first_of("/. ") == std::string::npos ? key : "\"" + key + "\"";
}

}  // namespace

toml::table parseTomlFile(const std::string& path, const std::string& what) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, what + " not found");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<int>(e.source().begin.line),
                     std::string("invalid TOML: ") + std::string(e.description()));
  }
}

TomlTable::TomlTable(const toml::table& table, std::string file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string TomlTable::qualify(const std::string& key) const {
  return "key '" + (prefix_.empty() ? "" : prefix_ + ".") + quoteKey(key) + "'";
}

int TomlTable::lineOf(const std::string& key) const {
  const toml::node* node = table_->get(key);
  return node ? static_cast<int>(node->source().begin.line) : line();
}

int TomlTable::line() const { return static_cast<int>(table_->source().begin.line); }

void TomlTable::fail(const std::string& key, const std::string& what) const {
  throw InputError(file_, lineOf(key), qualify(key) + ": " + what);
}

const toml::node* TomlTable::find(const std::string& key) {
  read_.insert(key);
  return table_->get(key);
}

std::optional<std::string> TomlTable::getString(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (auto s = node->value_exact<std::string>()) return *s;
  fail(key, "expected a string");
}

std::optional<double> TomlTable::getNumber(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_number()) fail(key, "expected a number");
  const double v = *node->value<double>();
  if (std::isnan(v)) fail(key, "expected a number, got nan");
  return v;
}

std::optional<int> TomlTable::getInteger(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_integer()) fail(key, "expected an integer");
  return static_cast<int>(*node->value<int64_t>());
}

std::optional<bool> TomlTable::getBoolean(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (auto b = node->value_exact<bool>()) return *b;
  fail(key, "expected true or false");
}

std::vector<std::string> TomlTable::getStringList(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return {};
  if (auto s = node->value_exact<std::string>()) return {*s};
  std::vector<std::string> list;
  if (const toml::array* array = node->as_array()) {
    for (const toml::node& element : *array) {
      auto s = element.value_exact<std::string>();
      if (!s) fail(key, "expected a string or an array of strings");
      list.push_back(*s);
    }
    return list;
  }
  fail(key, "expected a string or an array of strings");
}

namespace {

/// The array's numbers if it holds exactly `size` finite ones.
std::optional<std::vector<double>> numbersOf(const toml::array& array, int size) {
  if (static_cast<int>(array.size()) != size) return std::nullopt;
  std::vector<double> v;
  for (const toml::node& element : array) {
    if (!element.is_number()) return std::nullopt;
    v.push_back(*element.value<double>());
    if (!std::isfinite(v.back())) return std::nullopt;
  }
  return v;
}

}  // namespace

std::vector<double> TomlTable::getVector(const std::string& key, int size) {
  const toml::node* node = find(key);
  if (!node) return {};
  const toml::array* array = node->as_array();
  std::optional<std::vector<double>> v = array ? numbersOf(*array, size) : std::nullopt;
  if (!v) fail(key, "expected [" + std::to_string(size) + " finite numbers]");
  return *v;
}

std::vector<std::vector<double>> TomlTable::getVectorList(const std::string& key, int size) {
  const toml::node* node = find(key);
  if (!node) return {};
  const toml::array* array = node->as_array();
  const std::string expected =
      "expected [" + std::to_string(size) + " finite numbers] or an array of them";
  if (!array || array->empty()) fail(key, expected);
  if (auto one = numbersOf(*array, size)) return {*one};
  std::vector<std::vector<double>> list;
  for (const toml::node& element : *array) {
    const toml::array* inner = element.as_array();
    std::optional<std::vector<double>> v = inner ? numbersOf(*inner, size) : std::nullopt;
    if (!v) fail(key, expected);
    list.push_back(*v);
  }
  return list;
}

std::optional<Bounds> TomlTable::getBounds(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const char* expected =
      "expected a number (fixes the value) or [lower, upper] with lower <= upper";
  if (node->is_number()) {
    const double v = *node->value<double>();
    if (!std::isfinite(v)) fail(key, std::string(expected) + " (a fixed value must be finite)");
    return Bounds::fixed(v);
  }
  const toml::array* array = node->as_array();
  if (!array || array->size() != 2 || !(*array)[0].is_number() || !(*array)[1].is_number())
    fail(key, expected);
  const Bounds b{*(*array)[0].value<double>(), *(*array)[1].value<double>()};
  if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper)
    fail(key, std::string(expected) + ", got [" + std::to_string(b.lower) + ", " +
                  std::to_string(b.upper) + "]");
  return b;
}

std::optional<TomlTable> TomlTable::getTable(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::table* table = node->as_table();
  if (!table) fail(key, "expected a table");
  return TomlTable(*table, file_, (prefix_.empty() ? "" : prefix_ + ".") + quoteKey(key));
}

std::vector<TomlTable> TomlTable::getTableList(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return {};
  const std::string name = (prefix_.empty() ? "" : prefix_ + ".") + quoteKey(key);
  if (const toml::table* table = node->as_table()) return {TomlTable(*table, file_, name)};
  const toml::array* array = node->as_array();
  if (!array) fail(key, "expected a table or an array of tables");
  std::vector<TomlTable> list;
  for (size_t i = 0; i < array->size(); ++i) {
    const toml::table* table = (*array)[i].as_table();
    if (!table) fail(key, "expected a table or an array of tables");
    list.emplace_back(*table, file_, name + "[" + std::to_string(i) + "]");
  }
  return list;
}

bool TomlTable::isTable(const std::string& key) const {
  const toml::node* node = table_->get(key);
  return node && node->is_table();
}

std::vector<std::string> TomlTable::keys() {
  // toml++ keeps a table's keys sorted; the file's order (by line, then column) is what users
  // wrote, and goals keep it in the solution's objective terms.
  std::vector<std::pair<std::pair<int, int>, std::string>> ordered;
  for (const auto& [key, node] : *table_)
    ordered.push_back(
        {{static_cast<int>(key.source().begin.line), static_cast<int>(key.source().begin.column)},
         std::string(key.str())});
  std::sort(ordered.begin(), ordered.end());
  std::vector<std::string> keys;
  for (const auto& [where, key] : ordered) {
    keys.push_back(key);
    read_.insert(key);
  }
  return keys;
}

void TomlTable::checkNoUnknownKeys(const std::string& accepted) const {
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (!read_.count(name)) fail(name, "unknown key (expected one of: " + accepted + ")");
  }
}

}  // namespace musco
