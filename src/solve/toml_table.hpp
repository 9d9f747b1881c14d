#pragma once
// A table of a TOML file read key by key, for files whose every key must be known: each getter
// marks its key as read, checkNoUnknownKeys() then refuses the rest, and every error is an
// InputError "file:line: key 'a.b': what was expected". Only problem-file readers include this
// (toml++ is a private dependency of musco_solve).
#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ocp/variable.hpp"

namespace musco {

/// Parses a TOML file; InputError "file: <what> not found" or "file:line: invalid TOML: …".
toml::table parseTomlFile(const std::string& path, const std::string& what);

class TomlTable {
 public:
  /// `prefix`: the dotted path of this table ("" for the root), for messages.
  TomlTable(const toml::table& table, std::string file, std::string prefix);

  std::optional<std::string> getString(const std::string& key);
  std::optional<double> getNumber(const std::string& key);  ///< integers accepted
  std::optional<int> getInteger(const std::string& key);
  std::optional<bool> getBoolean(const std::string& key);
  /// A string or an array of strings.
  std::vector<std::string> getStringList(const std::string& key);
  /// `size` finite numbers, [a, b, …] (empty when the key is absent).
  std::vector<double> getVector(const std::string& key, int size);
  /// One such vector or an array of them ([[…], […]]).
  std::vector<std::vector<double>> getVectorList(const std::string& key, int size);
  /// A number fixes the value ([v, v]); [lower, upper] with lower ≤ upper bounds it.
  std::optional<Bounds> getBounds(const std::string& key);
  std::optional<TomlTable> getTable(const std::string& key);
  /// A table or an array of tables (inline or [[key]]), each named "prefix.key[i]".
  std::vector<TomlTable> getTableList(const std::string& key);
  bool isTable(const std::string& key) const;
  /// The keys of this table, in the order of the file (each marked read).
  std::vector<std::string> keys();

  /// Throws for the first key no getter asked for, naming the keys this table accepts.
  void checkNoUnknownKeys(const std::string& accepted) const;

  /// "key 'prefix.key'" (keys with '/' or '.' quoted).
  std::string qualify(const std::string& key) const;
  int lineOf(const std::string& key) const;
  int line() const;
  const std::string& file() const { return file_; }
  /// An InputError at `key`'s line.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const toml::node* find(const std::string& key);

  const toml::table* table_;
  std::string file_, prefix_;
  std::set<std::string> read_;
};

}  // namespace musco
