#pragma once
// Which columns `musco compare` compares, chosen from the reference table.
//
// A solution file (Moco's MocoTrajectory layout, which musco's `inverse` and `solve` write too)
// says in its header how many of its columns, in order, are states and controls:
// `num_states=S`, `num_controls=K`: columns 1…S are states, S+1…S+K controls (then multipliers,
// derivatives and parameters, never compared). Such a reference gives two groups, `states` and
// `controls`, each compared by Moco's criterion on its own (as Moco's regression tests do). Any
// other table (`id`, `geometry`, `static-optimization` outputs, kinematics) gives one group,
// `columns`, of all its columns.
//
// Patterns are ECMAScript regular expressions matched against the whole label (std::regex_match,
// as Moco's control-pattern goals match); `none` leaves the group out. `columns` picks among all
// the reference's columns, of any kind, as one group.
#include <optional>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace musco {

struct ColumnPatterns {
  std::optional<std::string> states, controls, columns;
};

struct ColumnGroup {
  std::string name;                    ///< "states", "controls" or "columns"
  std::optional<std::string> pattern;  ///< as given; none: every column of the group
  std::vector<std::string> labels;     ///< reference labels, in the reference's order
};

/// Throws InputError naming the reference and the header key when num_states/num_controls are
/// malformed, naming the option when a pattern is not a regular expression or matches nothing,
/// and when states/controls patterns are given for a reference that is not a solution file.
std::vector<ColumnGroup> selectColumnGroups(const Table& reference, const ColumnPatterns& patterns);

}  // namespace musco
