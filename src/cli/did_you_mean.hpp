#pragma once
// "Did you mean …?" for a mistyped name: the candidate of smallest edit distance (Levenshtein:
// insertions, deletions and substitutions of one character each cost 1), offered only when the
// distance is at most max(2, |word| / 3), so that a key unrelated to every option gets no
// suggestion.
#include <optional>
#include <string>
#include <vector>

namespace musco::cli {

int editDistance(const std::string& a, const std::string& b);

std::optional<std::string> closestName(const std::string& word,
                                       const std::vector<std::string>& candidates);

}  // namespace musco::cli
