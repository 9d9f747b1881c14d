#include "compare/column_groups.hpp"

#include <regex>

#include "common/error.hpp"

namespace musco {
namespace {

/// The header's `key=` count, if present: a non-negative integer within the column count.
std::optional<int> headerCount(const Table& t, const std::string& key) {
  const std::optional<std::string> text = t.metadataValue(key);
  if (!text) return std::nullopt;
  size_t used = 0;
  long value = -1;
  try {
    value = std::stol(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text->size() || value < 0 || value > t.numColumns())
    throw InputError(t.sourceFile, "header " + key,
                     "expected a count of columns between 0 and " + std::to_string(t.numColumns()) +
                         ", found '" + *text + "'");
  return static_cast<int>(value);
}

ColumnGroup makeGroup(const Table& reference, const std::string& name,
                      const std::optional<std::string>& pattern, const std::string& option,
                      int begin, int end) {
  ColumnGroup group{name, pattern, {}};
  if (!pattern) {
    group.labels.assign(reference.labels.begin() + begin, reference.labels.begin() + end);
    return group;
  }
  std::regex re;
  try {
    re = std::regex(*pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw InputError(option + " '" + *pattern + "': not a regular expression (" + e.what() + ")");
  }
  for (int c = begin; c < end; ++c)
    if (std::regex_match(reference.labels[c], re)) group.labels.push_back(reference.labels[c]);
  if (group.labels.empty())
    throw InputError(reference.sourceFile, option + " '" + *pattern + "'",
                     "matches none of the reference's " + std::to_string(end - begin) + " " + name +
                         " (the pattern must match the whole label, e.g. '.*/activation')");
  return group;
}

bool isNone(const std::optional<std::string>& p) { return p && *p == "none"; }

}  // namespace

std::vector<ColumnGroup> selectColumnGroups(const Table& reference,
                                            const ColumnPatterns& patterns) {
  const int all = static_cast<int>(reference.numColumns());
  if (patterns.columns) {
    if (patterns.states || patterns.controls)
      throw InputError("--columns excludes --states and --controls");
    return {makeGroup(reference, "columns", patterns.columns, "--columns", 0, all)};
  }
  const std::optional<int> states = headerCount(reference, "num_states");
  const std::optional<int> controls = headerCount(reference, "num_controls");
  if (!states || !controls) {
    if (patterns.states || patterns.controls)
      throw InputError(reference.sourceFile, 0,
                       "the reference has no num_states/num_controls header (it is not a "
                       "solution file): choose its columns with --columns");
    return {makeGroup(reference, "columns", std::nullopt, "", 0, all)};
  }
  if (*states + *controls > all)
    throw InputError(
        reference.sourceFile, "header num_states + num_controls",
        std::to_string(*states + *controls) + " exceeds the " + std::to_string(all) + " columns");
  std::vector<ColumnGroup> groups;
  if (!isNone(patterns.states) && (patterns.states || *states > 0))
    groups.push_back(makeGroup(reference, "states", patterns.states, "--states", 0, *states));
  if (!isNone(patterns.controls) && (patterns.controls || *controls > 0))
    groups.push_back(makeGroup(reference, "controls", patterns.controls, "--controls", *states,
                               *states + *controls));
  if (groups.empty())
    throw InputError(reference.sourceFile, 0,
                     "nothing to compare (no states or controls selected)");
  return groups;
}

}  // namespace musco
